// Scene files, small: turning feelers off (options.shadows = false, the CLI's --no-shadows) at
// stage shadows leaves exactly the picture of stage shading, pixel for pixel (docs/stages.md:
// shadows are the only thing stage shadows adds). With feelers on, the pictures differ
// (both scenes have objects casting shadows on their floors).
#include <gtest/gtest.h>

#include <filesystem>

#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

Image render_file(const std::string& relative, const RenderOptions& o, int width, int height) {
  SceneDescription d = load_scene_description(test::source_path(relative));
  d.camera.width = width;
  d.camera.height = height;
  const Scene scene = build_scene(d);
  const auto accel = make_accelerator(scene, o);
  const TextureSampler textures(scene, o.texture_filter);
  RenderStats stats;
  Image image = render_image(scene, *accel, o, textures, &stats);
  EXPECT_TRUE(stats.bad_pixels.empty()) << relative;
  return image;
}

using test::count_different;

void check_no_shadows_equals_shading(const std::string& scene_file) {
  RenderOptions shading, off, on;
  shading.stage = Stage::shading;
  off.stage = on.stage = Stage::shadows;
  off.shadows = false;
  shading.threads = off.threads = on.threads = 2;
  const Image a = render_file(scene_file, shading, 96, 72);
  const Image b = render_file(scene_file, off, 96, 72);
  const Image c = render_file(scene_file, on, 96, 72);
  ASSERT_EQ(a.width(), 96);
  ASSERT_EQ(b.height(), 72);
  EXPECT_EQ(count_different(a, b), 0);
  EXPECT_TRUE(a.data() == b.data());
  // The feelers do change the picture when they are on: the test can fail.
  EXPECT_GT(count_different(a, c), 20);
}

TEST(shadows_feelers_scenes, NoShadowsEqualsStageShadingLesson01) {
  check_no_shadows_equals_shading("lessons/01-primary-rays/scene.json");
}

TEST(shadows_feelers_scenes, NoShadowsEqualsStageShadingShowcase) {
  if (!std::filesystem::exists("/usr/share/glmark2/models/bunny.obj"))
    GTEST_SKIP() << "the showcase's bunny (glmark2-data) is not installed";
  check_no_shadows_equals_shading("scenes/showcase.json");
}

}  // namespace
}  // namespace raystep
