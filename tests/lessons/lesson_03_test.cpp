// Lesson 3's image checks: the reference image and the pixel the README traces. (The student's
// functions are checked by `raystep-student check 03`, student/checks/lesson_03.cpp.)
#include <gtest/gtest.h>

#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"
#include "support/trace_sample.hpp"
#include "trace/ray_tree.hpp"

namespace raystep {
namespace {

constexpr const char* kScene = "lessons/03-reflection/scene.json";

TEST(lesson_03, reference_image) {
  RenderOptions options;
  options.stage = Stage::reflection;
  const Image image = test::render_scene_file(kScene, options);
  const Image reference = read_image(test::source_path("lessons/03-reflection/reference.png"));
  const std::string diff = test::output_dir("lesson_03") + "/difference.png";
  const auto d = test::compare_images(image, reference, 1.5 / 255, diff);
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest << "; see " << diff;
}

// What section 5 of the README says about pixel (239, 70): a ray bouncing between the two
// mirrors until the depth limit, each ray's colour 0.2 C + 0.8 x its child's.
TEST(lesson_03, the_traced_pixel_bounces_to_the_depth_limit) {
  const Scene scene = build_scene(load_scene_description(test::source_path(kScene)));
  RenderOptions options;
  options.stage = Stage::reflection;
  const RayTree tree = test::trace_sample(scene, options, 239.5, 70.5);
  ASSERT_EQ(tree.rays.size(), 6u);
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(tree.rays[k].surface.has_value());
    EXPECT_EQ(scene.objects[tree.rays[k].surface->object].name,
              k % 2 == 0 ? "back mirror" : "front mirror");
    const Color want = 0.2 * tree.rays[k].surface->color + 0.8 * tree.rays[k + 1].result.color;
    EXPECT_NEAR(glm::length(tree.rays[k].result.color - want), 0.0, 1e-12);
  }
  EXPECT_TRUE(tree.rays[5].result.depth_limit);
  EXPECT_EQ(tree.rays[5].result.color, scene.ambient);
}

}  // namespace
}  // namespace raystep
