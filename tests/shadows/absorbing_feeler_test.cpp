// A feeler through an absorbing object keeps exp(-delta d) of the light over the path inside
// it (shadows/crossings.hpp, combine_crossings), d between the crossings that enter and leave
// the object. A slab of known thickness gives the answer in closed form: head on, slanted (the
// path is thickness / cos), from a point inside it, and to a light inside it.
#include <gtest/gtest.h>

#include <cmath>

#include "accel/brute_force.hpp"
#include "core/frame.hpp"
#include "optics/transparency.hpp"
#include "scene/build.hpp"
#include "scene/scene.hpp"
#include "shadows/feeler.hpp"

namespace raystep {
namespace {

constexpr double kDelta = 0.8, kThickness = 0.5, kTs = 0.6;  // the slab: z in [1, 1.5]

Scene slab() {
  SceneDescription d;
  MaterialDescription m;
  m.material.name = "glass";
  m.material.kt = kTs;  // the simple model: each surface lets through Kt, whatever the angle
  d.materials = {m};
  ObjectDescription o;
  o.name = "slab";
  BoxShape b;
  b.min = Vec3(-10, -10, 1.0);
  b.max = Vec3(10, 10, 1.0 + kThickness);
  o.geometry = Shape(b);
  o.material = "glass";
  o.attenuation = kDelta;
  d.objects = {o};
  return build_scene(d);
}

FeelerResult feel(const Scene& s, const Vec3& from, const Vec3& to) {
  const BruteForce brute(s, TriangleTest::frame);
  RayQuery q;
  q.frame = Frame::from_ray(from, to - from);
  q.ray = Ray{q.frame.world_origin(), glm::normalize(q.frame.world_direction())};
  q.t_max = glm::length(to - from);
  TraversalCounts counts;
  return cast_feeler(s, brute, TransparencyModel::simple, TriangleTest::frame, q, counts, nullptr);
}

TEST(absorbing_feeler, head_on_through_a_slab_keeps_exp_minus_delta_times_its_thickness) {
  const FeelerResult r = feel(slab(), {0.1, 0.2, 0.0}, {0.1, 0.2, 3.0});
  ASSERT_EQ(r.blockers.size(), 2u);
  EXPECT_NEAR(r.transmittance, kTs * kTs * std::exp(-kDelta * kThickness), 1e-12);
  // Recorded with the blocker where the path inside ends: the far face.
  ASSERT_EQ(r.absorption.size(), 2u);
  EXPECT_EQ(r.absorption[0], 1.0);
  EXPECT_NEAR(r.absorption[1], std::exp(-kDelta * kThickness), 1e-12);
}

TEST(absorbing_feeler, slanted_the_path_inside_is_the_thickness_over_the_cosine) {
  const double angle = 50.0 * 3.14159265358979323846 / 180.0;
  const Vec3 from{0.0, 0.0, 0.0};
  const Vec3 to = from + 4.0 * Vec3(std::sin(angle), 0.0, std::cos(angle));
  const FeelerResult r = feel(slab(), from, to);
  EXPECT_NEAR(r.transmittance, kTs * kTs * std::exp(-kDelta * kThickness / std::cos(angle)), 1e-12);
}

TEST(absorbing_feeler, from_inside_the_path_starts_at_the_feeler) {
  // A lit point 0.2 inside the slab: the feeler only leaves it, after 0.3 of glass.
  const FeelerResult r = feel(slab(), {0.1, 0.2, 1.2}, {0.1, 0.2, 3.0});
  ASSERT_EQ(r.blockers.size(), 1u);
  EXPECT_NEAR(r.transmittance, kTs * std::exp(-kDelta * 0.3), 1e-12);
}

TEST(absorbing_feeler, to_a_light_inside_the_path_ends_at_the_light) {
  const FeelerResult r = feel(slab(), {0.1, 0.2, 0.0}, {0.1, 0.2, 1.25});
  ASSERT_EQ(r.blockers.size(), 1u);
  EXPECT_NEAR(r.transmittance, kTs * std::exp(-kDelta * 0.25), 1e-12);
  ASSERT_EQ(r.absorption.size(), 1u);
  EXPECT_NEAR(r.absorption[0], std::exp(-kDelta * 0.25), 1e-12);
}

TEST(absorbing_feeler, clear_glass_absorbs_nothing) {
  Scene s = slab();
  s.objects[0].attenuation = 0.0;
  const FeelerResult r = feel(s, {0.1, 0.2, 0.0}, {0.1, 0.2, 3.0});
  EXPECT_DOUBLE_EQ(r.transmittance, kTs * kTs);
  EXPECT_EQ(r.absorption, (std::vector<double>{1.0, 1.0}));
}

}  // namespace
}  // namespace raystep
