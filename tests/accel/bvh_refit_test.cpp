// Bvh::refit: the tree built over triangles where they were, its corners and boxes recomputed
// after they moved, answers every ray exactly as brute force and as a BVH built anew over the
// moved triangles do (the same triangle at the same distance, to the bit): the refitted boxes
// bound the triangles as the built ones do, so only the traversal's work may differ.
#include <gtest/gtest.h>

#include <random>

#include "accel/brute_force.hpp"
#include "accel/bvh.hpp"
#include "core/frame.hpp"
#include "scene/scene.hpp"
#include "support/random_triangles.hpp"

namespace raystep {
namespace {

RayQuery query(const Vec3& origin, const Vec3& direction) {
  RayQuery q;
  q.frame = Frame::from_ray(origin, direction);
  q.ray = Ray{q.frame.world_origin(), glm::normalize(q.frame.world_direction())};
  return q;
}

// Half the triangles turned about OY and moved, as an object move moves one object.
void move_half(Scene& scene) {
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (size_t v = 0; v < scene.vertices.size() / 2; ++v) {
    Vec3& p = scene.vertices[v].position;
    p = Vec3(c * p.x + s * p.z + 0.8, p.y - 0.3, -s * p.x + c * p.z);
  }
}

TEST(bvh_refit, answers_as_brute_force_and_a_new_build_after_the_triangles_moved) {
  Scene scene = test::random_triangles_scene(3000, 5, -1.5, -0.5, 40, 30);
  Bvh refitted(scene, 1);
  move_half(scene);
  ASSERT_TRUE(refitted.refit(scene, 1));
  EXPECT_EQ(refitted.stats().refits, 1);
  const Bvh built(scene, 1);
  const BruteForce brute(scene, TriangleTest::frame);

  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 origin(u(rng), u(rng), 3.0 + u(rng));
    const Vec3 target(u(rng), u(rng), u(rng));
    const RayQuery q = query(origin, target - origin);
    TraversalCounts counts;
    const auto a = refitted.nearest(q, counts, nullptr);
    const auto b = built.nearest(q, counts, nullptr);
    const auto c = brute.nearest(q, counts, nullptr);
    ASSERT_EQ(a.has_value(), c.has_value()) << "ray " << i;
    ASSERT_EQ(b.has_value(), c.has_value()) << "ray " << i;
    if (!c) continue;
    ++hits;
    EXPECT_EQ(a->triangle, c->triangle) << "ray " << i;
    EXPECT_EQ(a->t, c->t) << "ray " << i;
    EXPECT_EQ(b->triangle, c->triangle) << "ray " << i;
  }
  EXPECT_GT(hits, 2000);
}

TEST(bvh_refit, refuses_a_scene_with_other_triangles) {
  Scene scene = test::random_triangles_scene(100, 3, -1.5, -0.5, 40, 30);
  Bvh bvh(scene, 1);
  scene.triangles.pop_back();
  EXPECT_FALSE(bvh.refit(scene, 1));
  EXPECT_EQ(bvh.stats().refits, 0);
}

}  // namespace
}  // namespace raystep
