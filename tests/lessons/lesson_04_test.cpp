// Lesson 4's checks: the reference image and the pixel the README traces (a Fresnel split and
// total internal reflection). The student's functions are checked by `raystep-student check 04`
// (student/checks/lesson_04.cpp).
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

constexpr const char* kScene = "lessons/04-refraction/scene.json";

TEST(lesson_04, reference_image) {
  RenderOptions options;
  options.stage = Stage::refraction;
  const Image image = test::render_scene_file(kScene, options);
  const Image reference = read_image(test::source_path("lessons/04-refraction/reference.png"));
  const std::string diff = test::output_dir("lesson_04") + "/difference.png";
  const auto d = test::compare_images(image, reference, 1.5 / 255, diff);
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest << "; see " << diff;
}

// What section 5 of the README says about pixel (196, 110): the primary ray splits at the
// slab's top by Fresnel (Kr = Part F, Kt = Part (1 - F)); its refracted ray meets a side face
// beyond the critical angle and is totally reflected (Kr = Part, no refracted child).
TEST(lesson_04, the_traced_pixel_shows_a_fresnel_split_and_total_internal_reflection) {
  const Scene scene = build_scene(load_scene_description(test::source_path(kScene)));
  RenderOptions options;
  options.stage = Stage::refraction;
  const RayTree tree = test::trace_sample(scene, options, 196.5, 110.5);
  ASSERT_GE(tree.rays.size(), 3u);
  const RayNode& top = tree.rays[0];
  ASSERT_TRUE(top.surface && top.secondary && top.secondary->fresnel);
  EXPECT_EQ(scene.objects[top.surface->object].name, "glass slab");
  const double f = *top.secondary->fresnel, part = top.secondary->part;
  EXPECT_NEAR(part, 0.9, 1e-12);
  EXPECT_NEAR(top.secondary->kr, part * f, 1e-12);
  EXPECT_NEAR(top.secondary->kt, part * (1.0 - f), 1e-12);
  ASSERT_EQ(top.children.size(), 2u);
  const RayNode& inside = tree.rays[top.children[1]];
  EXPECT_EQ(inside.start.kind, RayKind::refracted);
  ASSERT_TRUE(inside.surface && inside.secondary);
  EXPECT_FALSE(inside.surface->front_face);
  EXPECT_EQ(inside.surface->index_incident, 1.5);
  EXPECT_TRUE(inside.secondary->total_internal_reflection);
  EXPECT_NEAR(inside.secondary->kr, part, 1e-12);
  EXPECT_EQ(inside.secondary->kt, 0.0);
  EXPECT_EQ(inside.children.size(), 1u);
  EXPECT_NEAR(inside.result.attenuation, std::exp(-0.3 * inside.surface->t), 1e-12);
}

}  // namespace
}  // namespace raystep
