#include "shadows/feeler.hpp"

#include <algorithm>
#include <functional>

#include "accel/triangle_tester.hpp"
#include "plugins/plug_ins.hpp"

namespace raystep {

double surface_transmission(const Scene& scene, TransparencyModel model, uint32_t triangle,
                            const Vec3& direction) {
  return surface_transmission(scene, model, triangle, scene.face_normal(triangle), direction);
}

double surface_transmission(const Scene& scene, TransparencyModel model, uint32_t triangle,
                            const Vec3& face, const Vec3& direction) {
  const Triangle& tri = scene.triangles[triangle];
  return plugged::surface_transmission(model, scene.materials[tri.material],
                                       scene.objects[tri.object].refraction_index,
                                       glm::normalize(face), direction);
}

FeelerResult cast_feeler(const Scene& scene, const Accelerator& accel, TransparencyModel model,
                         TriangleTest test, const RayQuery& query, TraversalCounts& counts,
                         TraversalObserver* observer, bool list_blockers) {
  FeelerResult r;
  const TriangleTester exact(query, test);
  const bool confirm = accel.triangle_test() != test;  // else the search's hits are exact already
  // One list per thread, emptied and reused: a render casts about a million feelers, and a new
  // vector would be one allocation for each feeler that meets anything.
  thread_local std::vector<FeelerCrossing> crossings;
  crossings.clear();
  bool opaque = false;
  const auto visit = [&](const Hit& h) {
    double t = h.t;
    if (confirm) {
      const auto confirmed = exact(scene.vertex(h.triangle, 0), scene.vertex(h.triangle, 1),
                                   scene.vertex(h.triangle, 2));
      if (!confirmed || confirmed->t >= query.t_max)
        return true;  // a float near-miss: not a blocker
      t = confirmed->t;
    }
    const Vec3 face = scene.face_normal(h.triangle);  // once, for the next two questions
    const double k = surface_transmission(scene, model, h.triangle, face, query.ray.direction);
    const uint32_t object = scene.triangles[h.triangle].object;
    const bool entering = glm::dot(query.ray.direction, face) < 0.0;
    crossings.push_back({t, h.triangle, object, k, entering, scene.objects[object].attenuation});
    if (k <= 0.0) opaque = true;
    return !opaque;
  };
  // Passed by reference: a std::function made from the lambda itself would copy its captures to
  // the heap, once per feeler.
  accel.all_hits(query, std::cref(visit), counts, observer);
  // Along the ray, in a fixed order, so that every accelerator multiplies the same numbers in
  // the same order and the result is the same to the last bit; and so that the blockers are
  // listed nearest first, stopped by an opaque surface or not (docs/ray-tree-format.md).
  std::sort(crossings.begin(), crossings.end(),
            [](const FeelerCrossing& a, const FeelerCrossing& b) {
              return a.t < b.t || (a.t == b.t && a.triangle < b.triangle);
            });
  if (opaque) {
    // Which crossings were found before the search stopped depends on the accelerator's order;
    // none lets light through, whatever they are.
    r.transmittance = 0.0;
    if (!list_blockers) return r;  // nobody reads them: no two allocations per shadowed feeler
    for (const auto& c : crossings) r.blockers.push_back(c.triangle);
    r.absorption.assign(r.blockers.size(), 1.0);
    return r;
  }
  return plugged::combine_crossings(crossings, query.t_max);
}

}  // namespace raystep
