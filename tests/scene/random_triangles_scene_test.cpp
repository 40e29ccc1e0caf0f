// The experiments' random triangles (scene/random_triangles_scene.hpp): the shapes each kind
// promises, the same triangles from the same seed, and the scene they make.
#include "scene/random_triangles_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scene/build.hpp"

namespace raystep {
namespace {

TEST(random_triangles, sparse_small_ones_are_equilateral_of_circumradius_0_0025_in_the_cube) {
  const auto tris = random_triangles(500, 1, {.kind = RandomTriangleKind::sparse_small});
  ASSERT_EQ(tris.size(), 500u);
  for (const auto& t : tris) {
    const Vec3 c = (t[0] + t[1] + t[2]) / 3.0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(glm::length(t[k] - c), 0.0025, 1e-12);
      EXPECT_NEAR(glm::length(t[k] - t[(k + 1) % 3]), 0.0025 * std::sqrt(3.0), 1e-12);
      for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(c[a]), 1.0);
    }
  }
}

TEST(random_triangles, large_ones_span_at_most_1_2_a_side_and_none_is_flat) {
  const auto tris = random_triangles(500, 3, {.kind = RandomTriangleKind::large});
  ASSERT_EQ(tris.size(), 500u);
  for (const auto& t : tris) {
    for (int a = 0; a < 3; ++a) {
      const double lo = std::min({t[0][a], t[1][a], t[2][a]});
      const double hi = std::max({t[0][a], t[1][a], t[2][a]});
      EXPECT_LE(hi - lo, 1.2);
    }
    EXPECT_GE(glm::length(glm::cross(t[1] - t[0], t[2] - t[0])), 1e-3);
  }
}

TEST(random_triangles, log_sized_ones_stay_within_their_size_range) {
  RandomTriangleOptions o;
  o.kind = RandomTriangleKind::log_sized;
  o.log_size_lo = -2.0;
  o.log_size_hi = -1.0;  // each corner within 0.1 of the centre, per axis
  for (const auto& t : random_triangles(300, 5, o)) {
    for (int a = 0; a < 3; ++a) {
      const double lo = std::min({t[0][a], t[1][a], t[2][a]});
      const double hi = std::max({t[0][a], t[1][a], t[2][a]});
      EXPECT_LE(hi - lo, 0.2);
    }
  }
}

TEST(random_triangles, a_seed_gives_the_same_triangles_and_the_scene_holds_them) {
  const auto a = random_triangles(100, 7), b = random_triangles(100, 7),
             c = random_triangles(100, 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  RandomTriangleOptions o;
  o.eye = Vec3(0, 0, 4.2);
  o.width = 40;
  o.height = 30;
  const SceneDescription d = random_triangles_scene(100, 7, o);
  ASSERT_EQ(d.objects.size(), 1u);
  EXPECT_EQ(d.objects[0].name, "triangles");
  const Scene s = build_scene(d);
  ASSERT_EQ(s.triangles.size(), 100u);
  for (size_t i = 0; i < 100; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s.vertex(uint32_t(i), k), a[i][k]);
  EXPECT_EQ(s.camera.position, Vec3(0, 0, 4.2));
  EXPECT_EQ(s.camera.width, 40);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].position, Vec3(3, 5, 4.2));
}

}  // namespace
}  // namespace raystep
