// Lesson 7's checks: the exercise (a triangle's bounding sphere, SPEC 7 step 1) against the
// engine; the reference image; and stage hierarchies giving the very image of stage shadows
// with brute force (the hierarchy changes how the nearest triangle is found, never which).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "accel/sphere_tree.hpp"
#include "lessons/07-hierarchies/exercise.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

using SphereFn = std::function<std::optional<BoundingSphere>(const Vec3&, const Vec3&, const Vec3&)>;

// The first triangle on which fn disagrees with the engine, described; "" when none.
std::string first_disagreement(const SphereFn& fn) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::vector<std::array<Vec3, 3>> cases;
  for (int k = 0; k < 20000; ++k) {
    cases.push_back({Vec3{u(rng), u(rng), u(rng)}, Vec3{u(rng), u(rng), u(rng)}, Vec3{u(rng), u(rng), u(rng)}});
  }
  // An obtuse triangle (where the box centre and the circumcentre part company), a right
  // angle, a flat one in a coordinate plane, and a sliver.
  cases.push_back({Vec3{0, 0, 0}, Vec3{10, 0, 0}, Vec3{1, 1, 0}});
  cases.push_back({Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{0, 2, 0}});
  cases.push_back({Vec3{1, 2, 3}, Vec3{1, 5, 3}, Vec3{1, 2, 7}});
  cases.push_back({Vec3{0, 0, 0}, Vec3{100, 0.001, 0}, Vec3{50, 0.002, 0.001}});
  for (const auto& t : cases) {
    const BoundingSphere want = triangle_bounding_sphere(t[0], t[1], t[2]);
    const auto got = fn(t[0], t[1], t[2]);
    const double scale = 1e-9 * (1.0 + glm::length(want.center) + want.radius);
    const bool centre_ok = got && glm::length(got->center - want.center) <= scale;
    const bool radius_ok = got && std::abs(got->radius - want.radius) <= scale;
    if (!centre_ok || !radius_ok) {
      char b[400];
      std::snprintf(b, sizeof b,
                    "triangle (%g, %g, %g) (%g, %g, %g) (%g, %g, %g): expected centre (%g, %g, %g) radius %g, got %s",
                    t[0].x, t[0].y, t[0].z, t[1].x, t[1].y, t[1].z, t[2].x, t[2].y, t[2].z, want.center.x,
                    want.center.y, want.center.z, want.radius,
                    !got ? "nothing"
                         : (std::string(centre_ok ? "" : "a wrong centre ") + "(" + std::to_string(got->center.x) +
                            ", " + std::to_string(got->center.y) + ", " + std::to_string(got->center.z) +
                            ") radius " + std::to_string(got->radius) + (radius_ok ? "" : " (wrong radius)"))
                               .c_str());
      return b;
    }
  }
  return "";
}

TEST(lesson_07_exercise, matches_the_engine) {
  if (!lessons::triangle_sphere(Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0})) {
    GTEST_SKIP() << "exercise not done yet: complete lessons/07-hierarchies/exercise.cpp";
  }
  EXPECT_EQ(first_disagreement(lessons::triangle_sphere), "");
}

TEST(lesson_07_exercise, checker_accepts_the_engine_and_rejects_the_centroid) {
  EXPECT_EQ(first_disagreement([](const Vec3& a, const Vec3& b, const Vec3& c) {
              return std::optional<BoundingSphere>(triangle_bounding_sphere(a, b, c));
            }),
            "");
  // The trap: centring the sphere on the mean of the corners instead of the box's centre.
  const std::string wrong = first_disagreement([](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 m = (a + b + c) / 3.0;
    const double r = std::max({glm::length(a - m), glm::length(b - m), glm::length(c - m)});
    return std::optional<BoundingSphere>(BoundingSphere{m, r});
  });
  EXPECT_NE(wrong.find("a wrong centre"), std::string::npos) << wrong;
  // And a right centre with the radius to the nearest corner instead of the farthest.
  const std::string small = first_disagreement([](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 m = (glm::min(a, glm::min(b, c)) + glm::max(a, glm::max(b, c))) * 0.5;
    const double r = std::min({glm::length(a - m), glm::length(b - m), glm::length(c - m)});
    return std::optional<BoundingSphere>(BoundingSphere{m, r});
  });
  EXPECT_NE(small.find("wrong radius"), std::string::npos) << small;
}

TEST(lesson_07, reference_image) {
  RenderOptions options;
  options.stage = Stage::hierarchies;
  const Image image = test::render_scene_file("lessons/07-hierarchies/scene.json", options);
  const Image reference = read_image(test::source_path("lessons/07-hierarchies/reference.png"));
  const auto d = test::compare_images(image, reference, 1.5 / 255, test::output_dir("lesson_07") + "/difference.png");
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest;
}

TEST(lesson_07, hierarchies_equal_shadows_with_brute_force) {
  // 80x60: brute force tests every one of the scene's 2,888 triangles for every ray.
  RenderOptions options;
  options.stage = Stage::hierarchies;  // the sphere tree, nearest first
  const Image tree = test::render_scene_file("lessons/07-hierarchies/scene.json", options, 80, 60);
  options.sphere_tree_nearest_first = false;  // --sphere-order original
  const Image original = test::render_scene_file("lessons/07-hierarchies/scene.json", options, 80, 60);
  options.stage = Stage::shadows;
  options.accel = AccelKind::brute;
  const Image brute = test::render_scene_file("lessons/07-hierarchies/scene.json", options, 80, 60);
  options.accel = AccelKind::bvh;
  const Image bvh = test::render_scene_file("lessons/07-hierarchies/scene.json", options, 80, 60);
  const std::string dir = test::output_dir("lesson_07_equal");
  EXPECT_EQ(test::compare_images(tree, brute, 0.0, dir + "/tree-vs-brute.png").pixels_over, 0)
      << "stage hierarchies must equal stage shadows with --accel brute pixel for pixel";
  EXPECT_EQ(test::compare_images(original, brute, 0.0, dir + "/original-vs-brute.png").pixels_over, 0);
  EXPECT_EQ(test::compare_images(bvh, brute, 0.0, dir + "/bvh-vs-brute.png").pixels_over, 0);
}

}  // namespace
}  // namespace raystep
