// Lesson 7's checks: the reference image, and stage hierarchies giving the very image of stage
// shadows with brute force (the hierarchy changes how the nearest triangle is found, never
// which). (The student's exercise is checked by `raystep-student check 07`,
// student/checks/lesson_07.cpp.)
#include <gtest/gtest.h>

#include "accel/sphere_tree.hpp"
#include "render/renderer.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

TEST(lesson_07, reference_image) {
  RenderOptions options;
  options.stage = Stage::hierarchies;
  const Image image = test::render_scene_file("lessons/07-hierarchies/scene.json", options);
  const Image reference = read_image(test::source_path("lessons/07-hierarchies/reference.png"));
  const auto d = test::compare_images(image, reference, 1.5 / 255,
                                      test::output_dir("lesson_07") + "/difference.png");
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest;
}

TEST(lesson_07, hierarchies_equal_shadows_with_brute_force) {
  // 80x60: brute force tests every one of the scene's 2,888 triangles for every ray.
  RenderOptions options;
  options.stage = Stage::hierarchies;  // the sphere tree, nearest first
  const Image tree = test::render_scene_file("lessons/07-hierarchies/scene.json", options, 80, 60);
  options.sphere_tree_nearest_first = false;  // --sphere-order original
  const Image original =
      test::render_scene_file("lessons/07-hierarchies/scene.json", options, 80, 60);
  options.stage = Stage::shadows;
  options.accel = AccelKind::brute;
  const Image brute = test::render_scene_file("lessons/07-hierarchies/scene.json", options, 80, 60);
  options.accel = AccelKind::bvh;
  const Image bvh = test::render_scene_file("lessons/07-hierarchies/scene.json", options, 80, 60);
  const std::string dir = test::output_dir("lesson_07_equal");
  EXPECT_EQ(test::compare_images(tree, brute, 0.0, dir + "/tree-vs-brute.png").pixels_over, 0)
      << "stage hierarchies must equal stage shadows with --accel brute pixel for pixel";
  EXPECT_EQ(test::compare_images(original, brute, 0.0, dir + "/original-vs-brute.png").pixels_over,
            0);
  EXPECT_EQ(test::compare_images(bvh, brute, 0.0, dir + "/bvh-vs-brute.png").pixels_over, 0);
}

}  // namespace
}  // namespace raystep
