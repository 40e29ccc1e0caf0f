// Every accelerator answers the same question as brute force: the nearest triangle a
// ray hits, and every triangle on a shadow feeler's segment. The sphere tree (both child
// orders) and the BVH run the engine's own triangle test on the candidates their hierarchy
// leaves, so they must agree with brute force exactly: the same triangle, the same distance.
// Embree finds hits in float with its own test: it must find the same triangle except where
// two triangles meet within float rounding of the ray (a shared edge), and its distance must
// agree to 1e-5.
//
// Meshes: a subdivided sphere (closed, many shared edges), random triangles (overlapping,
// of all sizes and orientations) and the Stanford bunny (brute force on a sample of rays).
// Rays: random rays through the scene's box, rays aimed at random points, at vertices and at
// edges (where the tie rule decides), and the camera's primary rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>

#include "accel/brute_force.hpp"
#include "accel/bvh.hpp"
#include "accel/factory.hpp"
#include "accel/sphere_tree.hpp"
#include "core/frame.hpp"
#include "scene/build.hpp"
#include "scene/scene.hpp"
#include "support/random_triangles.hpp"

namespace raystep {
namespace {

constexpr const char* kBunny = "/usr/share/glmark2/models/bunny.obj";

// A query as the tracer forms one: the frame first, the world ray read off it.
RayQuery query(const Vec3& origin, const Vec3& direction,
               double t_max = std::numeric_limits<double>::infinity()) {
  RayQuery q;
  q.frame = Frame::from_ray(origin, direction);
  q.ray = Ray{q.frame.world_origin(), glm::normalize(q.frame.world_direction())};
  q.t_max = t_max;
  return q;
}

Scene sphere_scene() {
  SceneDescription d;
  d.materials.push_back({});
  d.materials.back().material.name = "m";
  ObjectDescription o;
  SphereShape s;
  s.center = Vec3(0.3, -0.2, 0.1);
  s.radius = 1.3;
  s.subdivisions = 4;  // 5120 triangles
  o.geometry = Shape{s};
  o.material = "m";
  d.objects.push_back(o);
  d.camera.position = Vec3(0.5, 0.8, 5.0);
  d.camera.look_at = Vec3(0.3, -0.2, 0.1);
  d.camera.width = 120;
  d.camera.height = 90;
  return build_scene(d);
}

// Sizes from 10^-3 to 10^-0.3: from specks to triangles crossing half the cube.
Scene random_triangles_scene(int n, unsigned seed) {
  return test::random_triangles_scene(n, seed, -3.0, -0.3, 120, 90);
}

Scene bunny_scene() {
  SceneDescription d;
  d.materials.push_back({});
  d.materials.back().material.name = "m";
  ObjectDescription o;
  o.geometry = MeshFile{kBunny};
  o.material = "m";
  d.objects.push_back(o);
  Scene s = build_scene(d);
  // Frame it: the camera in front of its box.
  Vec3 lo(1e300), hi(-1e300);
  for (const auto& v : s.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const Vec3 c = (lo + hi) * 0.5;
  s.camera.position = c + Vec3(0.2, 0.1, 2.6) * glm::length(hi - lo);
  s.camera.forward = c - s.camera.position;
  s.camera.up = Vec3(0, 1, 0);
  s.camera.orthonormalise();
  s.camera.width = 800;
  s.camera.height = 600;
  return s;
}

// Rays of every kind for a scene: random through its box, aimed at random points of random
// triangles, at vertices, at points on edges, and the camera's (every `camera_stride`th).
struct Rays {
  std::vector<RayQuery> queries;
  std::vector<bool> tie;  // aimed exactly at a vertex or an edge: rounding decides which triangle
};

Rays rays_for(const Scene& s, int random_count, unsigned seed, int camera_stride = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec3 lo(1e300), hi(-1e300);
  for (const auto& v : s.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const Vec3 c = (lo + hi) * 0.5, ext = (hi - lo);
  auto outside = [&] {
    // A point on a sphere around the box.
    Vec3 d;
    do {
      d = Vec3(u(rng) * 2 - 1, u(rng) * 2 - 1, u(rng) * 2 - 1);
    } while (glm::length(d) < 1e-3 || glm::length(d) > 1.0);
    return c + glm::normalize(d) * glm::length(ext) * 1.2;
  };
  auto inside = [&] { return lo + Vec3(u(rng), u(rng), u(rng)) * ext; };
  Rays out;
  const auto n = static_cast<uint32_t>(s.triangles.size());
  std::uniform_int_distribution<uint32_t> pick(0, n - 1);
  for (int i = 0; i < random_count; ++i) {
    const Vec3 o = (i % 3 == 0) ? inside() : outside();
    Vec3 target;
    switch (i % 4) {
      case 0:
        target = inside();
        break;   // anywhere
      case 1: {  // a random point of a random triangle
        const uint32_t t = pick(rng);
        double a = u(rng), b = u(rng);
        if (a + b > 1) a = 1 - a, b = 1 - b;
        target = s.vertex(t, 0) + a * (s.vertex(t, 1) - s.vertex(t, 0)) +
                 b * (s.vertex(t, 2) - s.vertex(t, 0));
        break;
      }
      case 2:
        target = s.vertex(pick(rng), int(u(rng) * 3) % 3);
        break;    // a vertex
      default: {  // a point on an edge
        const uint32_t t = pick(rng);
        const int k = int(u(rng) * 3) % 3;
        const double w = u(rng);
        target = s.vertex(t, k) * (1 - w) + s.vertex(t, (k + 1) % 3) * w;
      }
    }
    if (glm::length(target - o) < 1e-9) continue;
    out.queries.push_back(query(o, target - o));
    out.tie.push_back(i % 4 >= 2);
  }
  const Camera& cam = s.camera;
  int k = 0;
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      if (k++ % camera_stride) continue;
      const Ray r = cam.ray_through(x + 0.5, y + 0.5);
      out.queries.push_back(query(r.origin, r.direction));
      out.tie.push_back(false);
    }
  }
  return out;
}

struct Named {
  std::string name;
  std::unique_ptr<Accelerator> accel;
  bool exact;  // runs the engine's test: must agree with brute force exactly
};

std::vector<Named> accelerators(const Scene& s) {
  std::vector<Named> out;
  out.push_back({"spheres (nearest first)",
                 std::make_unique<SphereTree>(s, TriangleTest::frame, true), true});
  out.push_back({"spheres (original order)",
                 std::make_unique<SphereTree>(s, TriangleTest::frame, false), true});
  out.push_back({"bvh", std::make_unique<Bvh>(s), true});
  out.push_back({"bvh (one thread)", std::make_unique<Bvh>(s, 1), true});
  if (have_embree())
    out.push_back(
        {"embree", build_accelerator(AccelKind::embree, s, TriangleTest::frame, true), false});
  return out;
}

std::string describe(const RayQuery& q) {
  std::ostringstream o;
  o.precision(17);
  o << "ray from (" << q.ray.origin.x << ", " << q.ray.origin.y << ", " << q.ray.origin.z
    << ") along (" << q.ray.direction.x << ", " << q.ray.direction.y << ", " << q.ray.direction.z
    << ")";
  return o.str();
}

// Compares every accelerator's nearest() with brute force's on the rays (brute force on every
// `brute_stride`th). The exact ones must agree on every ray. Embree (float) is not asked about
// rays aimed at vertices and edges, and may differ on at most `embree_slack` of the others
// (rays grazing an edge or a silhouette within float rounding), with distances within 1e-4.
void expect_nearest_agree(const Scene& s, const Rays& rays, size_t brute_stride = 1,
                          double embree_slack = 2e-3, double min_hits = 0.1) {
  const auto& queries = rays.queries;
  const BruteForce brute_force(s, TriangleTest::frame);
  const Accelerator& brute = brute_force;
  std::vector<std::optional<Hit>> expected(queries.size());
  size_t checked = 0, hits = 0;
  for (size_t i = 0; i < queries.size(); i += brute_stride) {
    TraversalCounts c;
    expected[i] = brute.nearest(queries[i], c);
    ++checked;
    hits += expected[i].has_value();
  }
  EXPECT_GE(double(hits), min_hits * checked)
      << "too few rays hit anything for the test to mean much";
  for (const auto& a : accelerators(s)) {
    size_t wrong = 0, asked = 0;
    std::string first;
    for (size_t i = 0; i < queries.size(); i += brute_stride) {
      if (!a.exact && rays.tie[i]) continue;
      ++asked;
      TraversalCounts c;
      const auto got = a.accel->nearest(queries[i], c);
      const auto& want = expected[i];
      const bool same =
          got.has_value() == want.has_value() &&
          (!got || (got->triangle == want->triangle &&
                    (a.exact ? got->t == want->t && got->u == want->u && got->v == want->v
                             : std::abs(got->t - want->t) <= 1e-4 * want->t)));
      if (!same && wrong++ == 0) {
        std::ostringstream o;
        o.precision(9);
        o << describe(queries[i]) << ": brute force ";
        if (want)
          o << "triangle " << want->triangle << " at t = " << want->t;
        else
          o << "misses";
        o << ", " << a.name << " ";
        if (got)
          o << "triangle " << got->triangle << " at t = " << got->t;
        else
          o << "misses";
        first = o.str();
      }
    }
    if (a.exact) {
      EXPECT_EQ(wrong, 0u) << a.name << " disagrees with brute force on " << wrong << " of "
                           << asked << " rays; the first: " << first;
    } else {
      if (wrong > 0)
        std::printf("  (%s differs from brute force on %zu of %zu rays)\n", a.name.c_str(), wrong,
                    asked);
      EXPECT_LE(double(wrong), embree_slack * asked)
          << a.name << " disagrees with brute force on " << wrong << " of " << asked
          << " rays; the first: " << first;
    }
  }
}

// all_hits on random segments: the same set of triangles as brute force's (for Embree: except
// on rays aimed at vertices and edges, and on at most 0.2 % of the others), each triangle once.
void expect_all_hits_agree(const Scene& s, int count, unsigned seed,
                           size_t* repeated_out = nullptr) {
  const BruteForce brute(s, TriangleTest::frame);
  Rays rays = rays_for(s, count, seed, 1 << 30);
  auto& queries = rays.queries;
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<double> u(0.05, 1.5);
  Vec3 lo(1e300), hi(-1e300);
  for (const auto& v : s.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const double size = glm::length(hi - lo);
  for (auto& q : queries) q.t_max = u(rng) * size;  // segments ending anywhere, inside or beyond
  auto collect = [](const Accelerator& a, const RayQuery& q) {
    std::multiset<uint32_t> out;
    TraversalCounts c;
    a.all_hits(
        q,
        [&](const Hit& h) {
          out.insert(h.triangle);
          return true;
        },
        c);
    return out;
  };
  std::vector<std::multiset<uint32_t>> expected;
  size_t blocked = 0;
  for (const auto& q : queries) {
    expected.push_back(collect(brute, q));
    blocked += !expected.back().empty();
  }
  EXPECT_GT(blocked, queries.size() / 10);
  for (const auto& a : accelerators(s)) {
    size_t wrong = 0, asked = 0, repeated = 0;
    std::string first;
    for (size_t i = 0; i < queries.size(); ++i) {
      if (!a.exact && rays.tie[i]) continue;
      ++asked;
      const auto got = collect(*a.accel, queries[i]);
      const std::set<uint32_t> once(got.begin(), got.end());
      repeated += once.size() != got.size();
      const bool same = a.exact
                            ? got == expected[i]
                            : once == std::set<uint32_t>(expected[i].begin(), expected[i].end());
      if (!same && wrong++ == 0) {
        first = describe(queries[i]) + " up to t = " + std::to_string(queries[i].t_max) +
                ": brute force finds " + std::to_string(expected[i].size()) + " triangles, " +
                a.name + " " + std::to_string(got.size());
      }
    }
    // Each triangle once: the tracer multiplies the transmission of every blocker it is given,
    // so a triangle reported twice darkens the shadow of a transparent object twice. (The
    // exact accelerators are compared as multisets below; Embree has a test of its own.)
    if (repeated_out && !a.exact) *repeated_out += repeated;
    if (a.exact) {
      EXPECT_EQ(wrong, 0u) << a.name << ": " << first;
    } else {
      if (wrong > 0)
        std::printf("  (%s's all_hits differs on %zu of %zu segments)\n", a.name.c_str(), wrong,
                    asked);
      EXPECT_LE(double(wrong), 2e-3 * asked) << a.name << ": " << first;
    }
  }
  // Stopping early: visit returning false ends the search after that hit.
  for (const auto& a : accelerators(s)) {
    for (size_t i = 0; i < std::min<size_t>(queries.size(), 200); ++i) {
      int calls = 0;
      TraversalCounts c;
      a.accel->all_hits(
          queries[i],
          [&](const Hit&) {
            ++calls;
            return false;
          },
          c);
      EXPECT_LE(calls, 1) << a.name;
    }
  }
}

TEST(accelerators_agree, sphere_nearest) {
  const Scene s = sphere_scene();
  expect_nearest_agree(s, rays_for(s, 20000, 1));
}

TEST(accelerators_agree, random_triangles_nearest) {
  const Scene s = random_triangles_scene(3000, 2);
  expect_nearest_agree(s, rays_for(s, 20000, 3));
}

TEST(accelerators_agree, bunny_nearest) {
  if (!std::filesystem::exists(kBunny))
    GTEST_SKIP() << kBunny << " is missing (apt-get install glmark2-data)";
  const Scene s = bunny_scene();
  // Brute force tests all 69,666 triangles per ray: every 113th of the rays is enough.
  expect_nearest_agree(s, rays_for(s, 60000, 4, 7), 113);
}

TEST(accelerators_agree, sphere_all_hits) {
  const Scene s = sphere_scene();
  expect_all_hits_agree(s, 5000, 5);
}

TEST(accelerators_agree, random_triangles_all_hits) {
  const Scene s = random_triangles_scene(3000, 6);
  expect_all_hits_agree(s, 5000, 7);
}

// Embree's high-quality build uses spatial splits: a triangle may sit in several leaves, and the
// filter function that collects a feeler's hits is then called once per copy. all_hits must
// still report each triangle once (embree_module/embree_accelerator.cpp).
TEST(accelerators_agree, embree_all_hits_reports_each_triangle_once) {
  if (!have_embree()) GTEST_SKIP() << "this build has no Embree";
  size_t repeated = 0;
  expect_all_hits_agree(random_triangles_scene(3000, 6), 5000, 7, &repeated);
  EXPECT_EQ(repeated, 0u)
      << "embree's all_hits reported a triangle more than once on " << repeated
      << " segments; the tracer would multiply that blocker's transmission twice";
}

TEST(accelerators_agree, empty_scene_and_one_triangle) {
  Scene empty;
  for (const auto& a : accelerators(empty)) {
    TraversalCounts c;
    EXPECT_FALSE(a.accel->nearest(query(Vec3(0), Vec3(0, 0, 1)), c)) << a.name;
  }
  const Scene one = random_triangles_scene(1, 8);
  expect_nearest_agree(one, rays_for(one, 2000, 9), 1, 2e-3, 0.01);
}

// The sphere tree's statistics and invariants (SPEC 7): every triangle in exactly one node's
// list; each node's sphere holds the spheres of all the triangles below it; big triangles are
// those whose sphere exceeds a quarter of their node's.
void expect_sphere_tree_sane(const Scene& s) {
  for (bool nearest_first : {true, false}) {
    const SphereTree tree(s, TriangleTest::frame, nearest_first);
    const auto& nodes = tree.nodes();
    const auto& order = tree.triangle_order();
    const auto& st = tree.stats();
    ASSERT_FALSE(nodes.empty());
    EXPECT_EQ(st.nodes, nodes.size());
    std::vector<int> seen(s.triangles.size(), 0);
    for (const auto& n : nodes)
      for (uint32_t i = n.first; i < n.first + n.count; ++i) ++seen[order[i]];
    EXPECT_EQ(order.size(), s.triangles.size());
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; }))
        << "a triangle in no node's list, or in two";
    size_t leaves = 0, big = 0;
    for (size_t level = 0; level < st.big_per_level.size(); ++level) big += st.big_per_level[level];
    size_t own_in_interior = 0;
    for (const auto& n : nodes) {
      leaves += n.child_count == 0;
      if (n.child_count > 0) own_in_interior += n.count;
    }
    for (size_t i = 0; i < std::min<size_t>(nodes.size(), 500); ++i) {  // the top of the tree
      const auto& n = nodes[i];
      for (uint32_t k = 0; k < n.child_count; ++k) {
        EXPECT_EQ(nodes[n.first_child + k].level, n.level + 1);
      }
      // Every triangle below this node: its sphere inside the node's sphere.
      std::vector<uint32_t> stack{uint32_t(i)};
      while (!stack.empty()) {
        const auto& m = nodes[stack.back()];
        stack.pop_back();
        for (uint32_t j = m.first; j < m.first + m.count; ++j) {
          const uint32_t t = order[j];
          const Vec3 a = s.vertex(t, 0), b = s.vertex(t, 1), c = s.vertex(t, 2);
          const Vec3 center = (glm::min(a, glm::min(b, c)) + glm::max(a, glm::max(b, c))) * 0.5;
          const double r =
              std::max({glm::length(a - center), glm::length(b - center), glm::length(c - center)});
          EXPECT_LE(glm::length(center - n.center) + r, n.radius * (1 + 1e-12) + 1e-12)
              << "triangle " << t << " sticks out of node " << i;
          // A triangle kept in an interior node's own list is big for it.
          if (&m == &n && n.child_count > 0) {
            EXPECT_GT(r, n.radius / 4) << "triangle " << t << " at node " << i;
          }
        }
        for (uint32_t k = 0; k < m.child_count; ++k) stack.push_back(m.first_child + k);
      }
    }
    EXPECT_EQ(st.leaves, leaves);
    EXPECT_EQ(big, own_in_interior)
        << "big triangles per level must add up to the interior nodes' lists";
    size_t per_level = 0;
    for (size_t n : st.nodes_per_level) per_level += n;
    EXPECT_EQ(per_level, nodes.size());
    EXPECT_EQ(st.nodes_per_level.size(), size_t(st.depth) + 1);
  }
}

TEST(accelerators_agree, sphere_tree_statistics) {
  expect_sphere_tree_sane(sphere_scene());
  expect_sphere_tree_sane(random_triangles_scene(3000, 10));
}

// The BVH's invariants: each triangle in exactly one leaf, boxes that hold their contents.
TEST(accelerators_agree, bvh_structure) {
  const Scene s = random_triangles_scene(3000, 11);
  const Bvh bvh(s);
  const Bvh serial(s, 1);
  const auto& nodes = bvh.nodes();
  ASSERT_FALSE(nodes.empty());
  EXPECT_EQ(bvh.stats().nodes, serial.stats().nodes)
      << "the tree must not depend on the thread count";
  EXPECT_EQ(bvh.triangle_order(), serial.triangle_order());
  std::vector<int> seen(s.triangles.size(), 0);
  size_t leaves = 0;
  for (const auto& n : nodes) {
    for (int i = 0; i < n.used; ++i) {
      const glm::vec3 lo(n.lo_x[i], n.lo_y[i], n.lo_z[i]), hi(n.hi_x[i], n.hi_y[i], n.hi_z[i]);
      std::vector<uint32_t> tris;
      std::vector<uint32_t> stack{n.child[i]};
      while (!stack.empty()) {
        const uint32_t ref = stack.back();
        stack.pop_back();
        if (ref & 0x80000000u) {
          const uint32_t first = (ref & 0x7FFFFFFFu) >> 4, count = (ref & 15) + 1;
          for (uint32_t k = first; k < first + count; ++k) tris.push_back(bvh.triangle_order()[k]);
        } else {
          const auto& m = nodes[ref];
          for (int j = 0; j < m.used; ++j) stack.push_back(m.child[j]);
        }
      }
      for (uint32_t t : tris) {
        for (int k = 0; k < 3; ++k) {
          const Vec3 v = s.vertex(t, k);
          EXPECT_TRUE(v.x >= lo.x && v.y >= lo.y && v.z >= lo.z && v.x <= hi.x && v.y <= hi.y &&
                      v.z <= hi.z)
              << "triangle " << t << " outside its box";
        }
      }
      if (n.child[i] & 0x80000000u) {
        ++leaves;
        for (uint32_t t : tris) ++seen[t];
      }
    }
    for (int i = n.used; i < Bvh::kWidth; ++i)
      EXPECT_GT(n.lo_x[i], n.hi_x[i]) << "an unused slot must be empty";
  }
  EXPECT_EQ(leaves, bvh.stats().leaves);
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; }));
  EXPECT_GT(bvh.stats().sah_cost, 0.0);
  EXPECT_LE(bvh.stats().largest_leaf, 16u);
}

}  // namespace
}  // namespace raystep
