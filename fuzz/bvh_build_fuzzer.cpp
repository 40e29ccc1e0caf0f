// libFuzzer target: every accelerator (accel/factory.hpp) must build over any triangles with
// finite coordinates -- tiny, huge (up to the largest double, far beyond float range),
// denormal, degenerate, overlapping -- and answer a handful of rays without a crash or a
// sanitizer report; and the BVH must answer them as brute force does (see check_bvh_agrees).
//
// The input, read front to back (past its end every read gives zero bytes), is a list of
// triangles. Each starts with one byte, its kind: bits 0-1 choose how its corners are written,
//   0  a small grid: one signed byte per coordinate, divided by 8 (triangles that meet, overlap
//      and are hit often);
//   1  a float per coordinate;  2, 3  a double per coordinate;
// and bit 2 set makes the triangle share its first two corners with the previous triangle's
// last two (an edge shared exactly, as in a mesh). A float or double that is not finite
// becomes the largest finite value of its sign, so the very top of the range comes up often.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "accel/accelerator.hpp"
#include "accel/bvh.hpp"
#include "accel/factory.hpp"
#include "core/error.hpp"
#include "core/frame.hpp"
#include "scene/scene.hpp"

namespace {

using raystep::Vec3;

constexpr size_t kMaxTriangles = 256;  // brute force stays cheap: 256 tests a ray

class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), left_(size) {}
  bool empty() const { return left_ == 0; }

  template <class T>
  T take() {
    unsigned char bytes[sizeof(T)] = {};
    const size_t n = std::min(sizeof(T), left_);
    std::memcpy(bytes, data_, n);
    data_ += n;
    left_ -= n;
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

 private:
  const uint8_t* data_;
  size_t left_;
};

template <class T>
double finite_or_largest(T x) {
  if (std::isfinite(x)) return static_cast<double>(x);
  return std::signbit(x) ? -static_cast<double>(std::numeric_limits<T>::max())
                         : static_cast<double>(std::numeric_limits<T>::max());
}

double read_coordinate(ByteReader& in, int encoding) {
  switch (encoding) {
    case 0:
      return in.take<int8_t>() / 8.0;
    case 1:
      return finite_or_largest(in.take<float>());
    default:
      return finite_or_largest(in.take<double>());
  }
}

Vec3 read_corner(ByteReader& in, int encoding) {
  const double x = read_coordinate(in, encoding);
  const double y = read_coordinate(in, encoding);
  const double z = read_coordinate(in, encoding);
  return {x, y, z};
}

// One object, one default material: all an accelerator reads are the corners.
raystep::Scene read_scene(ByteReader& in) {
  raystep::Scene scene;
  scene.materials.emplace_back();
  while (!in.empty() && scene.triangles.size() < kMaxTriangles) {
    const auto kind = in.take<uint8_t>();
    const int encoding = kind & 3;
    const bool shares_edge = (kind & 4) != 0 && !scene.triangles.empty();
    const auto first = static_cast<uint32_t>(scene.vertices.size());
    raystep::Triangle t;
    if (shares_edge) {
      const raystep::Triangle& previous = scene.triangles.back();
      t.v = {previous.v[1], previous.v[2], first};
    } else {
      scene.vertices.push_back({read_corner(in, encoding)});
      scene.vertices.push_back({read_corner(in, encoding)});
      t.v = {first, first + 1, first + 2};
    }
    scene.vertices.push_back({read_corner(in, encoding)});
    scene.triangles.push_back(t);
  }
  raystep::Object all;  // one object holding every triangle; its fields by name, as Object grows
  all.name = "fuzz";
  all.triangle_count = static_cast<uint32_t>(scene.triangles.size());
  scene.objects.push_back(all);
  return scene;
}

bool is_finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Embree takes coordinates only up to 1.844e18 in size (its FLT_LARGE): its own assertion
// ray.valid() aborts on a ray whose origin lies further out. raystep never asks that of it --
// scenes are refused past 1e9 (scene/limits.hpp) -- so Embree is given only scenes and rays
// inside its range here; the engine's own searches are given everything.
constexpr double kEmbreeLargest = 1.844e18;
bool within(const Vec3& v, double largest) {
  return std::abs(v.x) <= largest && std::abs(v.y) <= largest && std::abs(v.z) <= largest;
}
bool within(const raystep::Scene& scene, double largest) {
  return std::all_of(scene.vertices.begin(), scene.vertices.end(),
                     [&](const raystep::Vertex& v) { return within(v.position, largest); });
}
bool within_embree_range(const Vec3& v) { return within(v, kEmbreeLargest); }
bool within_embree_range(const raystep::Scene& scene) { return within(scene, kEmbreeLargest); }

// A ray from `origin` towards `target`, formed as the tracer forms one (the frame first, the
// world ray read off it). Every step is kept from overflowing: halves are subtracted, and the
// direction is scaled so that its largest component is 1 before it is normalised. A ray that
// still cannot be written in finite numbers is left out: the tracer never makes one, since
// the camera and the lights are limited to 1e9 (scene/limits.hpp).
std::optional<raystep::RayQuery> ray_towards(const Vec3& origin, const Vec3& target) {
  Vec3 d = 0.5 * target - 0.5 * origin;
  const double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!(largest > 0.0) || !std::isfinite(largest)) return std::nullopt;
  d /= largest;
  raystep::RayQuery q;
  q.frame = raystep::Frame::from_ray(origin, d);
  for (double e : q.frame.elements()) {
    if (!std::isfinite(e)) return std::nullopt;
  }
  q.ray = raystep::Ray{q.frame.world_origin(), glm::normalize(q.frame.world_direction())};
  if (!is_finite(q.ray.origin) || !is_finite(q.ray.direction)) return std::nullopt;
  return q;
}

Vec3 centroid(const raystep::Scene& scene, uint32_t t) {
  return scene.vertex(t, 0) / 3.0 + scene.vertex(t, 1) / 3.0 + scene.vertex(t, 2) / 3.0;
}

// A handful of rays: from the centre of the scene's box, from the world's origin and from a
// point off to one side, towards the centres of the first triangles (so rays do hit), and from
// the box's centre along three axes.
std::vector<raystep::RayQuery> some_rays(const raystep::Scene& scene) {
  std::vector<raystep::RayQuery> rays;
  if (scene.vertices.empty()) return rays;
  Vec3 lo = scene.vertices[0].position, hi = lo;
  for (const auto& v : scene.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const Vec3 centre = 0.5 * lo + 0.5 * hi;
  const Vec3 origins[] = {centre, Vec3(0.0), Vec3(0.3, -0.7, 5.0)};
  const uint32_t targets = std::min<uint32_t>(4, static_cast<uint32_t>(scene.triangles.size()));
  for (const Vec3& origin : origins) {
    for (uint32_t t = 0; t < targets; ++t) {
      if (auto q = ray_towards(origin, centroid(scene, t))) rays.push_back(*q);
    }
  }
  for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)}) {
    if (auto q = ray_towards(centre, centre + axis)) rays.push_back(*q);
  }
  return rays;
}

[[noreturn]] void fail(const char* what, const raystep::RayQuery& q,
                       const std::optional<raystep::Hit>& brute,
                       const std::optional<raystep::Hit>& other) {
  std::fprintf(
      stderr,
      "bvh-build fuzzer: %s\n  ray origin (%.17g %.17g %.17g) direction (%.17g %.17g %.17g)\n",
      what, q.ray.origin.x, q.ray.origin.y, q.ray.origin.z, q.ray.direction.x, q.ray.direction.y,
      q.ray.direction.z);
  if (brute) std::fprintf(stderr, "  brute: triangle %u at t = %.17g\n", brute->triangle, brute->t);
  if (other) std::fprintf(stderr, "  other: triangle %u at t = %.17g\n", other->triangle, other->t);
  std::abort();
}

// Whether the point where the ray meets the distance `t` lies in the triangle's bounding box
// (widened by a little, for the rounding of origin + t direction). A hit outside it is not a
// point of the triangle: the frame test answers so on a degenerate triangle (three corners on a
// line, or nearly), where it divides by an area of about zero.
bool hit_lies_on_triangle(const raystep::Scene& scene, const raystep::RayQuery& q,
                          const raystep::Hit& h) {
  const Vec3 p = q.ray.origin + h.t * q.ray.direction;
  Vec3 lo = scene.vertex(h.triangle, 0), hi = lo;
  for (int k = 1; k < 3; ++k) {
    lo = glm::min(lo, scene.vertex(h.triangle, k));
    hi = glm::max(hi, scene.vertex(h.triangle, k));
  }
  for (int axis = 0; axis < 3; ++axis) {
    const double size =
        std::max({std::abs(lo[axis]), std::abs(hi[axis]), std::abs(q.ray.origin[axis]), h.t});
    const double slack = 1e-9 * size;
    if (!(p[axis] >= lo[axis] - slack && p[axis] <= hi[axis] + slack)) return false;
  }
  return true;
}

// The BVH's boxes only choose which triangles are tested; each is then tested on the same
// corners, in the same order, with the same double-precision test as brute force (accel/bvh.hpp,
// "Exactness"). What must therefore hold on any input, however degenerate:
//  - a BVH hit is one of brute force's hits, so brute force hits too, and not farther away;
//  - the boxes hold their triangles (they are rounded outwards), so where brute force's nearest
//    hit is a point of its triangle, the BVH finds it: a hit at the same distance.
// Not required: that the BVH finds a "hit" of brute force that lies off its triangle (see
// hit_lies_on_triangle): the BVH rightly skips a box the ray does not meet, and takes the next
// hit. The header promises the same bits; the distance is compared with a relative tolerance of
// 1e-9 all the same, so that this check survives a future BVH that reorders the test's
// arithmetic, while a triangle the boxes wrongly skipped (a farther hit, or none) still fails.
void check_bvh_agrees(const raystep::Scene& scene, const raystep::RayQuery& q,
                      const std::optional<raystep::Hit>& brute,
                      const std::optional<raystep::Hit>& bvh) {
  const auto tolerance = [](double t) { return 1e-9 * std::max(1.0, std::abs(t)); };
  if (bvh && !brute) fail("the BVH hits where brute force finds nothing", q, brute, bvh);
  if (bvh && bvh->t < brute->t - tolerance(brute->t))
    fail("the BVH hits nearer than brute force", q, brute, bvh);
  if (!brute || !hit_lies_on_triangle(scene, q, *brute)) return;
  if (!bvh) fail("the BVH misses a triangle brute force hits", q, brute, bvh);
  if (std::abs(bvh->t - brute->t) > tolerance(brute->t))
    fail("the BVH and brute force disagree on the hit distance", q, brute, bvh);
}

// all_hits must only report hits on the segment 0 < t < t_max (accel/accelerator.hpp). Checked
// for the engine's own searches, which run its double-precision test; Embree intersects in
// float and may round a distance just past the segment's end.
void check_all_hits(const raystep::Accelerator& accel, const raystep::RayQuery& q,
                    bool check_segment) {
  raystep::TraversalCounts counts;
  accel.all_hits(
      q,
      [&](const raystep::Hit& h) {
        if (check_segment && !(h.t > 0.0 && h.t < q.t_max))
          fail(("all_hits of " + accel.name() + " reports a hit off the segment").c_str(), q, {},
               h);
        return true;
      },
      counts);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ByteReader in(data, size);
  const raystep::Scene scene = read_scene(in);

  std::vector<raystep::AccelKind> kinds = {raystep::AccelKind::brute, raystep::AccelKind::spheres,
                                           raystep::AccelKind::bvh};
  if (raystep::have_embree() && within_embree_range(scene))
    kinds.push_back(raystep::AccelKind::embree);
  std::vector<std::unique_ptr<raystep::Accelerator>> accels;
  for (auto kind : kinds) {
    try {
      // The frame test: the one the BVH confirms its hits with, so brute force is comparable.
      accels.push_back(raystep::build_accelerator(kind, scene, raystep::TriangleTest::frame, true));
    } catch (const raystep::InputError&) {
      return 0;  // an accelerator may refuse a scene it cannot hold, with a message
    }
  }
  const raystep::Accelerator& brute = *accels[0];

  // Beyond Bvh::kExactRange the BVH's float boxes reach to infinity and it may miss a hit
  // (bvh.hpp, "Range"): there it is only asked to answer without fault.
  const bool scene_in_bvh_range = within(scene, raystep::Bvh::kExactRange);
  const std::string embree_name = raystep::accel_name(raystep::AccelKind::embree);
  const std::string bvh_name = raystep::accel_name(raystep::AccelKind::bvh);
  for (raystep::RayQuery q : some_rays(scene)) {
    raystep::TraversalCounts counts;
    const std::optional<raystep::Hit> brute_hit = brute.nearest(q, counts);
    const bool embree_may = within_embree_range(q.ray.origin);
    const bool bvh_exact = scene_in_bvh_range && within(q.ray.origin, raystep::Bvh::kExactRange);
    for (const auto& accel : accels) {
      if (accel->name() == embree_name && !embree_may) continue;
      const std::optional<raystep::Hit> hit = accel->nearest(q, counts);
      if (accel->name() == bvh_name && bvh_exact) check_bvh_agrees(scene, q, brute_hit, hit);
    }
    // Shadow feelers: a segment ending at the nearest hit, or a long one past everything.
    q.t_max = brute_hit ? brute_hit->t : 1e30;
    for (const auto& accel : accels) {
      if (accel->name() == embree_name && !(embree_may && q.t_max <= kEmbreeLargest)) continue;
      check_all_hits(*accel, q, accel->name() != embree_name);
    }
  }
  return 0;
}
