#include "accel/brute_force.hpp"

#include "accel/triangle_tester.hpp"
#include "scene/scene.hpp"

namespace raystep {

std::optional<Hit> BruteForce::nearest(const RayQuery& query, TraversalCounts& counts,
                                       TraversalObserver* observer) const {
  const TriangleTester test(query, test_);
  std::optional<Hit> best;
  double t_best = query.t_max;
  const auto n = static_cast<uint32_t>(scene_.triangles.size());
  for (uint32_t i = 0; i < n; ++i) {
    const auto& v = scene_.triangles[i].v;
    auto h = test(scene_.vertices[v[0]].position, scene_.vertices[v[1]].position,
                  scene_.vertices[v[2]].position);
    // Strictly nearer: of two hits at the same distance (a shared edge) the first one listed wins.
    if (h && h->t < t_best) {
      t_best = h->t;
      best = Hit{h->t, h->u, h->v, i};
    }
  }
  counts.triangles += n;
  if (observer) observer->triangles_tested(n);
  return best;
}

void BruteForce::all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                          TraversalCounts& counts, TraversalObserver* observer) const {
  const TriangleTester test(query, test_);
  const auto n = static_cast<uint32_t>(scene_.triangles.size());
  uint32_t tested = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const auto& v = scene_.triangles[i].v;
    ++tested;
    auto h = test(scene_.vertices[v[0]].position, scene_.vertices[v[1]].position,
                  scene_.vertices[v[2]].position);
    if (h && h->t < query.t_max && !visit(Hit{h->t, h->u, h->v, i})) break;
  }
  counts.triangles += tested;
  if (observer) observer->triangles_tested(tested);
}

}  // namespace raystep
