// The renderer's promise (render/renderer.hpp): every pixel depends on nothing but the scene,
// so the image is the same bit for bit whatever the number of threads, the order the tiles
// are done in, or how many times it is rendered.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

class render_determinism : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists("/usr/share/glmark2/models/bunny.obj"))
      GTEST_SKIP() << "the showcase's bunny (glmark2-data) is not installed";
    SceneDescription d = load_scene_description(test::source_path("scenes/showcase.json"));
    d.camera.width = 120;
    d.camera.height = 90;
    scene_ = std::make_unique<Scene>(build_scene(d));
  }
  Image render(int threads, TextureFilter filter = TextureFilter::mipmap) const {
    RenderOptions o;
    o.stage = Stage::shadows;
    o.accel = AccelKind::bvh;
    o.threads = threads;
    o.texture_filter = filter;
    const auto accel = make_accelerator(*scene_, o);
    const TextureSampler textures(*scene_, o.texture_filter);  // a fresh texture cache each time
    RenderStats stats;
    Image image = render_image(*scene_, *accel, o, textures, &stats);
    EXPECT_TRUE(stats.bad_pixels.empty());
    EXPECT_FALSE(stats.cancelled);
    return image;
  }
  std::unique_ptr<Scene> scene_;
};

TEST_F(render_determinism, OneAndTwoThreadsGiveTheSameBits) {
  for (TextureFilter filter : {TextureFilter::mipmap, TextureFilter::nearest}) {
    const Image one = render(1, filter);
    const Image two = render(2, filter);
    ASSERT_EQ(one.width(), 120);
    ASSERT_EQ(one.height(), 90);
    ASSERT_EQ(one.data().size(), two.data().size());
    // Exact equality of the float arrays (not a tolerance).
    EXPECT_TRUE(one.data() == two.data()) << "filter " << int(filter);
    // And not a blank picture.
    float lo = one.data()[0], hi = lo;
    for (float v : one.data()) lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_GT(hi - lo, 0.3f);
  }
}

TEST_F(render_determinism, TwoRunsGiveTheSameBits) {
  const Image first = render(2);
  const Image second = render(2);
  EXPECT_TRUE(first.data() == second.data());
}

}  // namespace
}  // namespace raystep
