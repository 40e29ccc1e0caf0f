// Lesson 6's checks: the reference image, stage shadows without feelers = stage shading, and
// the pixel the README traces. (The student's exercise is checked by `raystep-student check 06`,
// student/checks/lesson_06.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "shadows/feeler.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"
#include "trace/ray_tree.hpp"

namespace raystep {
namespace {

constexpr const char* kScene = "lessons/06-shadows/scene.json";

const Scene& lesson_scene() {
  static const Scene scene = build_scene(load_scene_description(test::source_path(kScene)));
  return scene;
}

RayTree trace_pixel(const Scene& scene, const RenderOptions& options, const Accelerator& accel,
                    double px, double py) {
  const TextureSampler textures(scene, options.texture_filter);
  const Tracer tracer(scene, accel, options, textures);
  RayTreeRecorder recorder;
  RayCounts counts;
  tracer.sample(px, py, counts, &recorder);
  return recorder.take();
}

std::string blocker_names(const Scene& scene, const std::vector<uint32_t>& blockers) {
  std::set<std::string> names;
  for (uint32_t b : blockers) names.insert(scene.objects[scene.triangles[b].object].name);
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "nothing" : s;
}

TEST(lesson_06, reference_image) {
  RenderOptions options;
  options.stage = Stage::shadows;
  const Image image = test::render_scene_file(kScene, options);
  const Image reference = read_image(test::source_path("lessons/06-shadows/reference.png"));
  const std::string diff = test::output_dir("lesson_06") + "/difference.png";
  const auto d = test::compare_images(image, reference, 1.5 / 255, diff);
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest << "; see " << diff;
}

// --no-shadows at stage shadows sends no feeler, and is then stage shading, pixel for pixel.
TEST(lesson_06, no_shadows_equals_stage_shading) {
  RenderOptions options;
  options.stage = Stage::shadows;
  options.shadows = false;
  const Image without = test::render_scene_file(kScene, options);
  options.stage = Stage::shading;
  options.shadows = true;
  const Image shading = test::render_scene_file(kScene, options);
  const std::string dir = test::output_dir("lesson_06_no_shadows");
  const auto d = test::compare_images(without, shading, 0.0, dir + "/difference.png");
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest;
}

// What section 5 of the README says about pixel (168, 138), on the floor: the crate stops the
// left light (one opaque blocker is enough), and the glass ball lets through Part (1 - F) at
// each of its two surfaces of the right light.
TEST(lesson_06, the_traced_pixel_is_shadowed_by_the_crate_and_the_glass) {
  const Scene& scene = lesson_scene();
  RenderOptions options;
  options.stage = Stage::shadows;
  const auto accel = make_accelerator(scene, options);
  const RayTree tree = trace_pixel(scene, options, *accel, 168.5, 138.5);
  const RayNode& ray = tree.root();
  ASSERT_TRUE(ray.surface.has_value());
  EXPECT_EQ(scene.objects[ray.surface->object].name, "floor");
  ASSERT_EQ(ray.lights.size(), 2u);
  EXPECT_EQ(blocker_names(scene, ray.lights[0].blockers), "crate");
  EXPECT_EQ(ray.lights[0].blockers.size(), 1u);
  EXPECT_EQ(ray.lights[0].transmittance, Color(0.0));
  EXPECT_EQ(blocker_names(scene, ray.lights[1].blockers), "glass ball");
  EXPECT_EQ(ray.lights[1].blockers.size(), 2u);
  EXPECT_GT(ray.lights[1].transmittance.r, 0.7);
  EXPECT_LT(ray.lights[1].transmittance.r, 0.81);  // below Part^2: Fresnel takes its share
}

}  // namespace
}  // namespace raystep
