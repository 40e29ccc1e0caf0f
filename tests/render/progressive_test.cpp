// Progressive rendering (render/progressive.hpp): the passes of blocks 8, 4, 2, 1 trace every
// pixel exactly once between them, the coarse pass one pixel of every 8 x 8 block, and the last
// leaves the image render_image makes, bit for bit, at every stage and with anti-aliasing.
#include "render/progressive.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>
#include <vector>

#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

bool have_bunny() { return std::filesystem::exists("/usr/share/glmark2/models/bunny.obj"); }

Scene showcase(int width, int height) {
  SceneDescription d = load_scene_description(test::source_path("scenes/showcase.json"));
  d.camera.width = width;
  d.camera.height = height;
  return build_scene(d);
}

struct Passes {
  std::vector<int> blocks;
  std::vector<int64_t> traced;
  std::vector<uint64_t> primary_rays;
  std::vector<bool> last;
  std::vector<Image> images;
  bool finished = false;
};

Passes render_in_passes(const Scene& scene, const RenderOptions& o) {
  const auto accel = make_accelerator(scene, o);
  const TextureSampler textures(scene, o.texture_filter);
  std::atomic<bool> cancel{false};
  Passes p;
  p.finished =
      render_progressive(scene, *accel, o, textures, cancel, [&](const ProgressivePass& pass) {
        p.blocks.push_back(pass.block);
        p.traced.push_back(pass.traced);
        p.primary_rays.push_back(pass.counts.by_kind[int(RayKind::primary)]);
        p.last.push_back(pass.last);
        p.images.push_back(pass.image);
      });
  return p;
}

Image render_whole(const Scene& scene, const RenderOptions& o) {
  const auto accel = make_accelerator(scene, o);
  const TextureSampler textures(scene, o.texture_filter);
  return render_image(scene, *accel, o, textures);
}

TEST(progressive, the_last_pass_is_render_image_bit_for_bit_at_every_stage) {
  if (!have_bunny()) GTEST_SKIP() << "the showcase's bunny (glmark2-data) is not installed";
  // Neither side a multiple of 8, so the blocks at the edges are cut. Stages primary and frames
  // test every triangle (brute force) and hierarchies walks the sphere tree: a smaller image.
  const Scene scene = showcase(100, 75), small = showcase(36, 27);
  struct Case {
    Stage stage;
    bool antialias;
    TransparencyModel transparency = TransparencyModel::refraction;
  };
  const std::vector<Case> cases = {
      {Stage::primary, false},    {Stage::frames, true},
      {Stage::reflection, false}, {Stage::refraction, false, TransparencyModel::simple},
      {Stage::shading, true},     {Stage::shadows, false},
      {Stage::shadows, true},     {Stage::hierarchies, false},
  };
  for (const Case& c : cases) {
    RenderOptions o;
    o.stage = c.stage;
    o.antialias = c.antialias;
    o.transparency = c.transparency;
    o.threads = 2;
    SCOPED_TRACE(std::string(stage_name(c.stage)) + (c.antialias ? " --aa" : ""));
    const bool slow = resolve_accel(o) != AccelKind::bvh;
    const Scene& s = slow ? small : scene;
    const Passes p = render_in_passes(s, o);
    ASSERT_TRUE(p.finished);
    ASSERT_EQ(p.images.size(), kProgressiveBlocks.size());
    EXPECT_EQ(test::count_different(p.images.back(), render_whole(s, o)), 0);
  }
}

TEST(progressive, each_pixel_is_traced_once_and_the_coarse_pass_traces_one_per_block) {
  if (!have_bunny()) GTEST_SKIP() << "the showcase's bunny (glmark2-data) is not installed";
  const int w = 101, h = 67;  // 13 x 9 blocks of 8, the last column and row cut
  const Scene scene = showcase(w, h);
  RenderOptions o;
  o.threads = 2;
  const Passes p = render_in_passes(scene, o);
  ASSERT_TRUE(p.finished);
  EXPECT_EQ(p.blocks, std::vector<int>(kProgressiveBlocks.begin(), kProgressiveBlocks.end()));
  EXPECT_EQ(p.last, (std::vector<bool>{false, false, false, true}));
  ASSERT_EQ(p.traced.size(), 4u);
  EXPECT_EQ(p.traced[0], 13 * 9);                    // ceil(101 / 8) * ceil(67 / 8)
  EXPECT_EQ(p.traced[1], 26 * 17 - 13 * 9);          // the grid of 4 less that of 8
  EXPECT_EQ(p.traced[2], 51 * 34 - 26 * 17);         // of 2 less that of 4
  EXPECT_EQ(p.traced[3], int64_t(w) * h - 51 * 34);  // the rest
  EXPECT_EQ(p.traced[0] + p.traced[1] + p.traced[2] + p.traced[3], int64_t(w) * h);
  // One primary ray a traced pixel (no --aa): the rays say the same as the pixel counts.
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(p.primary_rays[k], uint64_t(p.traced[k])) << k;
  // Each pass paints a block with the colour of its top-left pixel, which is already final.
  const Image& final_image = p.images.back();
  for (size_t k = 0; k < 3; ++k) {
    const int b = p.blocks[k];
    int64_t wrong = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const Color got = p.images[k].at(x, y), want = final_image.at(x / b * b, y / b * b);
        wrong += std::memcmp(&got, &want, sizeof got) != 0;
      }
    }
    EXPECT_EQ(wrong, 0) << "pass of block " << b;
  }
}

TEST(progressive, cancelled_before_the_first_pass_it_calls_nothing) {
  if (!have_bunny()) GTEST_SKIP() << "the showcase's bunny (glmark2-data) is not installed";
  const Scene scene = showcase(64, 48);
  RenderOptions o;
  o.threads = 2;
  const auto accel = make_accelerator(scene, o);
  const TextureSampler textures(scene, o.texture_filter);
  std::atomic<bool> cancel{true};
  int calls = 0;
  EXPECT_FALSE(render_progressive(scene, *accel, o, textures, cancel,
                                  [&](const ProgressivePass&) { ++calls; }));
  EXPECT_EQ(calls, 0);
}

TEST(progressive, cancelled_from_another_thread_it_stops_within_a_few_tiles) {
  if (!have_bunny()) GTEST_SKIP() << "the showcase's bunny (glmark2-data) is not installed";
  // 800 x 600 with --aa: about 2 million primary rays, several seconds on two threads.
  const Scene scene = showcase(800, 600);
  RenderOptions o;
  o.threads = 2;
  o.antialias = true;
  const auto accel = make_accelerator(scene, o);
  const TextureSampler textures(scene, o.texture_filter);
  std::atomic<bool> cancel{false};
  std::vector<int> blocks;
  using clock = std::chrono::steady_clock;
  clock::time_point cancelled_at;
  std::thread canceller;
  const bool finished =
      render_progressive(scene, *accel, o, textures, cancel, [&](const ProgressivePass& pass) {
        blocks.push_back(pass.block);
        if (blocks.size() > 1) return;
        // After the coarse pass, from another thread.
        canceller = std::thread([&] {
          std::this_thread::sleep_for(std::chrono::milliseconds(30));
          cancelled_at = clock::now();
          cancel = true;
        });
      });
  const auto returned = clock::now();
  canceller.join();
  EXPECT_FALSE(finished);
  ASSERT_FALSE(blocks.empty());
  EXPECT_EQ(blocks.front(), 8);
  EXPECT_NE(blocks.back(), 1);  // the final pass was never reported
  // A tile of 16 x 16 pixels (256 pixels, 1024 rays) is the most a thread finishes after the
  // flag is set; half a second allows for a loaded machine.
  EXPECT_LT(std::chrono::duration<double>(returned - cancelled_at).count(), 0.5);
}

}  // namespace
}  // namespace raystep
