// Lesson 1's checks: the reference image, and the student's exercise against the engine.
#include <gtest/gtest.h>

#include <cstdio>

#include "lessons/exercises.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

using DirectionFn = std::function<std::optional<Vec3>(const Camera&, int, int)>;

Camera lesson_camera() {
  return build_scene(load_scene_description(test::source_path("lessons/01-primary-rays/scene.json"))).camera;
}

// The check itself: "" when `fn` gives the engine's direction for every pixel, else the first
// difference, in the words a student reads.
std::string first_wrong_pixel(const Camera& camera, const DirectionFn& fn) {
  for (int j = 0; j < camera.height; ++j) {
    for (int i = 0; i < camera.width; ++i) {
      const Vec3 expected = camera.ray_through(i + 0.5, j + 0.5).direction;
      const auto got = fn(camera, i, j);
      if (!got || glm::length(*got - expected) > 1e-9) {
        char buffer[200];
        std::snprintf(buffer, sizeof buffer, "pixel (%d, %d): expected (%.2f, %.2f, %.2f), got (%.2f, %.2f, %.2f)",
                      i, j, expected.x, expected.y, expected.z, got ? got->x : NAN, got ? got->y : NAN,
                      got ? got->z : NAN);
        return buffer;
      }
    }
  }
  return "";
}

TEST(lesson_01_exercise, matches_the_engine) {
  const Camera camera = lesson_camera();
  if (!lessons::primary_ray_direction(camera, 0, 0)) {
    GTEST_SKIP() << "exercise not done yet: complete lessons/01-primary-rays/exercise.cpp";
  }
  EXPECT_EQ(first_wrong_pixel(camera, lessons::primary_ray_direction), "");
}

TEST(lesson_01_exercise, checker_accepts_the_engine_and_rejects_a_flipped_image) {
  const Camera camera = lesson_camera();
  EXPECT_EQ(first_wrong_pixel(camera, [](const Camera& c, int i, int j) {
              return std::optional<Vec3>(c.ray_through(i + 0.5, j + 0.5).direction);
            }), "");
  // The classic mistake: rows counted upwards.
  const std::string wrong = first_wrong_pixel(camera, [](const Camera& c, int i, int j) {
    return std::optional<Vec3>(c.ray_through(i + 0.5, c.height - (j + 0.5)).direction);
  });
  EXPECT_NE(wrong.find("pixel (0, 0)"), std::string::npos) << wrong;
}

TEST(lesson_01, reference_image) {
  RenderOptions options;
  options.stage = Stage::primary;
  const Image image = test::render_scene_file("lessons/01-primary-rays/scene.json", options);
  const Image reference = read_image(test::source_path("lessons/01-primary-rays/reference.png"));
  const std::string diff = test::output_dir("lesson_01") + "/difference.png";
  const auto d = test::compare_images(image, reference, 1.5 / 255, diff);
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest << "; see " << diff;
}

}  // namespace
}  // namespace raystep
