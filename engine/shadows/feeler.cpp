#include "shadows/feeler.hpp"

#include <algorithm>

#include "accel/triangle_tester.hpp"
#include "optics/fresnel.hpp"
#include "optics/refract.hpp"

namespace raystep {

double surface_transmission(const Scene& scene, TransparencyModel model, uint32_t triangle,
                            const Vec3& direction) {
  const Triangle& tri = scene.triangles[triangle];
  const Material& m = scene.materials[tri.material];
  if (model == TransparencyModel::simple) return m.kt;
  const double part = m.part();
  const double index = scene.objects[tri.object].refraction_index;
  if (part <= 0.0 || index > kMetalIndex) return 0.0;
  const Vec3 n = glm::normalize(scene.face_normal(triangle));
  const Vec3 facing = glm::dot(direction, n) < 0.0 ? n : -n;
  const auto t = refract(direction, facing, 1.0, index);
  if (!t) return 0.0;
  return part * (1.0 - fresnel_unpolarised(1.0, index, t->cos_incident, t->cos_transmitted));
}

FeelerResult cast_feeler(const Scene& scene, const Accelerator& accel, TransparencyModel model,
                         TriangleTest test, const RayQuery& query, TraversalCounts& counts,
                         TraversalObserver* observer) {
  FeelerResult r;
  const TriangleTester exact(query, test);
  const bool confirm = accel.triangle_test() != test;  // else the search's hits are exact already
  struct Crossing {
    double t;
    uint32_t triangle;
    double transmission;  // computed once: it costs a Fresnel evaluation
  };
  std::vector<Crossing> crossings;
  bool opaque = false;
  accel.all_hits(
      query,
      [&](const Hit& h) {
        double t = h.t;
        if (confirm) {
          const auto confirmed = exact(scene.vertex(h.triangle, 0), scene.vertex(h.triangle, 1),
                                       scene.vertex(h.triangle, 2));
          if (!confirmed || confirmed->t >= query.t_max) return true;  // a float near-miss: not a blocker
          t = confirmed->t;
        }
        const double k = surface_transmission(scene, model, h.triangle, query.ray.direction);
        crossings.push_back({t, h.triangle, k});
        if (k <= 0.0) opaque = true;
        return !opaque;
      },
      counts, observer);
  if (opaque) {
    r.transmittance = 0.0;
    for (const auto& c : crossings) r.blockers.push_back(c.triangle);
    std::sort(r.blockers.begin(), r.blockers.end());
    return r;
  }
  // Along the ray, in a fixed order. A feeler through an edge (or vertex) shared by triangles
  // of one surface hits all of them -- the tie rule's price for having no cracks -- but crosses
  // the surface once: hits of the same object at the same distance count as one crossing.
  std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) {
    return a.t < b.t || (a.t == b.t && a.triangle < b.triangle);
  });
  for (size_t i = 0; i < crossings.size(); ++i) {
    const Crossing& c = crossings[i];
    const bool same_crossing = !r.blockers.empty() &&
                               scene.triangles[r.blockers.back()].object == scene.triangles[c.triangle].object &&
                               c.t - crossings[i - 1].t <= 1e-9 * (1.0 + c.t);
    if (same_crossing) continue;
    r.blockers.push_back(c.triangle);
    r.transmittance *= c.transmission;
  }
  return r;
}

}  // namespace raystep
