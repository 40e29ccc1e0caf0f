// A feeler through an edge shared by two triangles of a surface hits both (the tie rule lets
// no ray slip through), but crosses the surface once: its transmission must count once.
#include <gtest/gtest.h>

#include "accel/brute_force.hpp"
#include "accel/bvh.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "shadows/feeler.hpp"

namespace raystep {
namespace {

Scene glass_pane() {
  // A closed box, 0.1 thick; its top and bottom faces are split along the diagonal x = -z.
  return build_scene(parse_scene_description(R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 5, 5], "look_at": [0, 0, 0] },
    "materials": [ { "name": "glass", "ka": 0, "kd": 0.1, "ks": 0, "kt": 0.6 } ],
    "objects": [ { "name": "pane", "shape": { "type": "box", "min": [-1, 1, -1], "max": [1, 1.1, 1] },
                   "material": "glass" } ] })",
                                             "pane.json"));
}

double through(const Scene& scene, const Accelerator& accel, const Vec3& from) {
  const Vec3 light{from.x, 5.0, from.z};  // straight above
  RayQuery q;
  q.ray = Ray{from, glm::normalize(light - from)};
  q.frame = Frame::from_ray(from, light - from);
  q.t_max = glm::length(light - from);
  TraversalCounts counts;
  return cast_feeler(scene, accel, TransparencyModel::simple, TriangleTest::frame, q, counts,
                     nullptr)
      .transmittance;
}

TEST(shadows_feelers_edges, a_surface_crossed_on_its_diagonal_counts_once) {
  const Scene scene = glass_pane();
  const BruteForce brute(scene, TriangleTest::frame);
  const Bvh bvh(scene);
  for (const Accelerator* accel :
       {static_cast<const Accelerator*>(&brute), static_cast<const Accelerator*>(&bvh)}) {
    SCOPED_TRACE(accel->name());
    EXPECT_NEAR(through(scene, *accel, {0.3, 0.0, 0.2}), 0.36, 1e-12);     // inside both faces
    EXPECT_NEAR(through(scene, *accel, {0.0, 0.0, 0.0}), 0.36, 1e-12);     // on both diagonals
    EXPECT_NEAR(through(scene, *accel, {0.25, 0.0, -0.25}), 0.36, 1e-12);  // on the diagonal x = -z
  }
}

}  // namespace
}  // namespace raystep
