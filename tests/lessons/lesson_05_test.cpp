// Lesson 5's checks: the reference image and the pixel the README traces. The student's functions
// are checked by `raystep-student check 05` (student/checks/lesson_05.cpp).
#include <gtest/gtest.h>

#include <cmath>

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

constexpr const char* kScene = "lessons/05-shading/scene.json";

TEST(lesson_05, reference_image) {
  RenderOptions options;
  options.stage = Stage::shading;
  const Image image = test::render_scene_file(kScene, options);
  const Image reference = read_image(test::source_path("lessons/05-shading/reference.png"));
  const std::string diff = test::output_dir("lesson_05") + "/difference.png";
  const auto d = test::compare_images(image, reference, 1.5 / 255, diff);
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest << "; see " << diff;
}

// What section 5 of the README says about pixel (205, 106), near the smooth ball's highlight:
// its shading normal is interpolated (it differs from the face normal); the omni light adds a
// diffuse and a specular term; the warm spot would light it but the point is outside its cone;
// the hard spot is behind the surface. The colour is the Whitted sum of all that.
TEST(lesson_05, the_traced_pixel_is_the_whitted_sum) {
  const Scene scene = build_scene(load_scene_description(test::source_path(kScene)));
  RenderOptions options;
  options.stage = Stage::shading;
  const RayTree tree = test::trace_sample(scene, options, 205.5, 106.5);
  const RayNode& ray = tree.root();
  ASSERT_TRUE(ray.surface.has_value());
  EXPECT_EQ(scene.objects[ray.surface->object].name, "smooth ball");
  EXPECT_GT(glm::length(ray.surface->shading_normal - ray.surface->geometric_normal), 1e-3);
  ASSERT_EQ(ray.lights.size(), 3u);
  EXPECT_EQ(ray.lights[0].spot, 1.0);
  EXPECT_GT(ray.lights[0].specular.r, 0.05);
  EXPECT_EQ(ray.lights[1].spot, 0.0);
  EXPECT_GT(ray.lights[1].n_dot_l, 0.0);
  EXPECT_EQ(ray.lights[1].diffuse, Color(0.0));
  EXPECT_LT(ray.lights[2].n_dot_l, 0.0);
  EXPECT_EQ(ray.lights[2].diffuse, Color(0.0));
  Color sum = ray.result.ambient;
  for (const auto& l : ray.lights) sum += l.diffuse + l.specular;
  EXPECT_NEAR(glm::length(sum - ray.result.color), 0.0, 1e-12);
  EXPECT_EQ(tree.rays.size(), 1u);  // an opaque ball, and no shadow feelers before lesson 6
}

}  // namespace
}  // namespace raystep
