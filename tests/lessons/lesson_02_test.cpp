// Lesson 2's image checks: stage frames = stage primary, and the reference image. (The student's
// functions are checked by `raystep-student check 02`, student/checks/lesson_02.cpp.)
#include <gtest/gtest.h>

#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

TEST(lesson_02, reference_image_and_frames_equal_primary) {
  RenderOptions options;
  options.stage = Stage::frames;
  const Image frames = test::render_scene_file("lessons/02-local-frames/scene.json", options);
  options.stage = Stage::primary;
  const Image primary = test::render_scene_file("lessons/02-local-frames/scene.json", options);
  const std::string dir = test::output_dir("lesson_02");
  const auto same = test::compare_images(frames, primary, 0.0, dir + "/frames-vs-primary.png");
  EXPECT_EQ(same.pixels_over, 0) << "stage frames must equal stage primary pixel for pixel";
  const Image reference = read_image(test::source_path("lessons/02-local-frames/reference.png"));
  const auto d = test::compare_images(frames, reference, 1.5 / 255, dir + "/difference.png");
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest;
}

}  // namespace
}  // namespace raystep
