#include "render/interface.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "accel/triangle_tester.hpp"

namespace raystep {

namespace {

bool meets_front(const Scene& scene, uint32_t triangle, const Vec3& direction) {
  return glm::dot(direction, scene.face_normal(triangle)) < 0.0;
}

}  // namespace

InterfaceFaces faces_at_interface(const Scene& scene, const Accelerator& accel, TriangleTest test,
                                  const RayQuery& query, const FaceCrossing& nearest, double across,
                                  TraversalCounts& counts) {
  // A face `across` away from the surface is across / cos(theta) away along the ray. Nearly
  // parallel to the surface that grows without bound; 100 offsets is where it stops.
  const Vec3 n = glm::normalize(scene.face_normal(nearest.triangle));
  const double along = across / std::max(std::abs(glm::dot(query.ray.direction, n)), 0.01);
  // The search covers the window on both sides of the hit: a float accelerator may have
  // reported either of two coincident faces as the nearest. Every face's distance, the
  // nearest's too, is measured by one query, so that their order does not depend on which
  // face the accelerator reported.
  const double start = std::max(0.0, nearest.t - along);
  RayQuery window;
  window.ray = Ray{query.ray.at(start), query.ray.direction};
  window.frame = query.frame.shifted_z(start);
  window.t_max = nearest.t + along - start;
  const TriangleTester exact(window, test);
  const bool confirm = accel.triangle_test() != test;

  // One list per thread, emptied and reused (no allocation per transparent hit); nothing in
  // the search below comes back here, so one list is enough.
  thread_local std::vector<FaceCrossing> found;
  found.clear();
  bool found_nearest = false;
  const auto visit = [&](const Hit& h) {
    const uint32_t object = scene.triangles[h.triangle].object;
    // The nearest's own surface is the nearest triangle; its neighbours across an edge or
    // a vertex are the same crossing.
    if (object == nearest.object && h.triangle != nearest.triangle) return true;
    Hit e = h;
    if (confirm) {
      const auto c = exact(scene.vertex(h.triangle, 0), scene.vertex(h.triangle, 1),
                           scene.vertex(h.triangle, 2));
      if (!c) return true;  // a float near-miss
      e.t = c->t;
      e.u = c->u;
      e.v = c->v;
    }
    const double t = start + e.t;
    if (std::abs(t - nearest.t) > along) return true;
    if (h.triangle == nearest.triangle) found_nearest = true;
    found.push_back(
        {h.triangle, object, meets_front(scene, h.triangle, query.ray.direction), t, e.u, e.v});
    return true;
  };
  // By reference: a std::function made from the lambda itself would copy its captures to the
  // heap on every call.
  accel.all_hits(window, std::cref(visit), counts);
  if (!found_nearest) found.push_back(nearest);  // missed by a hair in the window's frame
  // Nearest first, ties by triangle: the same faces in the same order from every accelerator.
  std::sort(found.begin(), found.end(), [](const FaceCrossing& a, const FaceCrossing& b) {
    return a.t < b.t || (a.t == b.t && a.triangle < b.triangle);
  });
  InterfaceFaces r;
  for (const FaceCrossing& f : found) {
    if (r.count == static_cast<int>(r.faces.size())) break;
    const bool seen = std::any_of(r.begin(), r.end(),
                                  [&](const FaceCrossing& g) { return g.object == f.object; });
    if (seen) continue;  // one face per object: the nearest of its faces here
    // The nearest keeps the values of the search that found it, so that a surface with no
    // neighbour is shaded exactly as before.
    r.faces[r.count++] = f.triangle == nearest.triangle ? nearest : f;
  }
  return r;
}

const FaceCrossing& shown_face(const InterfaceFaces& faces) {
  for (const FaceCrossing& f : faces)
    if (f.front) return f;
  return faces.faces[0];
}

MediumStack media_before(const MediumStack& media, const InterfaceFaces& faces) {
  MediumStack before = media;
  for (const FaceCrossing& f : faces)
    if (!f.front && !before.contains(f.object)) before = before.entering(f.object);
  return before;
}

MediumStack media_beyond(const MediumStack& before, const InterfaceFaces& faces,
                         const std::vector<double>& volumes) {
  MediumStack beyond = before;
  std::array<const FaceCrossing*, MediumStack::kCapacity> entered{};
  int count = 0;
  for (const FaceCrossing& f : faces) {
    if (f.front)
      entered[count++] = &f;
    else
      beyond = beyond.leaving(f.object);
  }
  // Larger first, so the smaller is innermost; ties by object index, for a fixed answer.
  std::sort(entered.begin(), entered.begin() + count,
            [&](const FaceCrossing* a, const FaceCrossing* b) {
              const double va = volumes[a->object], vb = volumes[b->object];
              return va > vb || (va == vb && a->object < b->object);
            });
  for (int i = 0; i < count; ++i) beyond = beyond.entering(entered[i]->object);
  return beyond;
}

std::vector<double> object_volumes(const Scene& scene) {
  std::vector<double> volumes(scene.objects.size(), 0.0);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    if (o.triangle_count == 0) continue;
    Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (uint32_t t = o.first_triangle; t < o.first_triangle + o.triangle_count; ++t) {
      for (int k = 0; k < 3; ++k) {
        lo = glm::min(lo, scene.vertex(t, k));
        hi = glm::max(hi, scene.vertex(t, k));
      }
    }
    const Vec3 size = hi - lo;
    volumes[i] = size.x * size.y * size.z;
  }
  return volumes;
}

}  // namespace raystep
