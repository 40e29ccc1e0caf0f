// Lesson 1's reference image (the student's functions are checked by raystep-student check 1,
// tests/lessons/student_build_test.cpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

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
