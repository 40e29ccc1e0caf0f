// Adaptive depth control (--min-weight, RenderOptions::min_weight; lesson 3): a ray whose
// weight, the product of the Kr, Kt and attenuations from the eye, is below the threshold is
// not traced and returns Ia. Checked on the hall of mirrors with glass in it, where every hit
// on the glass doubles the rays: the cut keeps a pixel at depth 64 to a few thousand rays, the
// weights recorded in the tree multiply as the terms say, and on the showcase the cut changes
// no pixel by more than the threshold.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"
#include "support/trace_sample.hpp"
#include "trace/ray_tree.hpp"

namespace raystep {
namespace {

Scene load(const std::string& relative, int width = 0, int height = 0) {
  SceneDescription d = load_scene_description(test::source_path(relative));
  if (width > 0) {
    d.camera.width = width;
    d.camera.height = height;
  }
  return build_scene(d);
}

// The rays one sample of pixel (x, y) traces, and its tree.
uint64_t rays_of_pixel(const Scene& scene, const RenderOptions& options, int x, int y,
                       RayTree* tree = nullptr) {
  RayCounts counts;
  RayTree traced = test::trace_sample(scene, options, x + 0.5, y + 0.5, &counts);
  if (tree) *tree = std::move(traced);
  return counts.total();
}

// The simple transparency model: the glass sends a reflected ray of Kr = 0.3 and a transmitted
// one of Kt = 0.6 from every hit, so the tree really doubles at each glass hit.
RenderOptions hall_options(int depth, double min_weight) {
  RenderOptions o;
  o.stage = Stage::shadows;
  o.transparency = TransparencyModel::simple;
  o.accel = AccelKind::bvh;
  o.depth = depth;
  o.min_weight = min_weight;
  return o;
}

TEST(adaptive_depth, a_hall_of_mirrors_at_depth_64_needs_a_few_thousand_rays) {
  const Scene hall = load("scenes/hall-of-mirrors.json");
  // The weights of one generation add up to at most 0.9^g (Kr + Kt is at most 0.9 on every
  // surface): no more than 255 * 0.9^g rays of generation g can weigh 1/255 or more, some
  // 2,600 in all, each with at most two children and a shadow feeler.
  const uint64_t cut = rays_of_pixel(hall, hall_options(64, 1.0 / 255.0), 160, 120);
  EXPECT_LT(cut, 4 * 2600u);
  // Without the cut, depth 18 already takes many times as many (depth 64 would not end).
  const uint64_t uncut = rays_of_pixel(hall, hall_options(18, 0.0), 160, 120);
  EXPECT_GT(uncut, 5 * cut) << "cut at depth 64: " << cut << " rays";
}

TEST(adaptive_depth, weights_multiply_from_the_eye_and_the_cut_follows_them) {
  const Scene hall = load("scenes/hall-of-mirrors.json");
  const double threshold = 1.0 / 255.0;
  RayTree tree;
  rays_of_pixel(hall, hall_options(64, threshold), 160, 120, &tree);
  int cut = 0, checked = 0;
  for (const RayNode& n : tree.rays) {
    if (n.start.parent < 0) {
      EXPECT_EQ(n.start.weight, 1.0);
      continue;
    }
    const RayNode& parent = tree.rays[n.start.parent];
    if (n.start.kind == RayKind::shadow) {
      EXPECT_EQ(n.start.weight, parent.start.weight);
      continue;
    }
    ASSERT_TRUE(parent.secondary);
    const double k =
        n.start.kind == RayKind::reflected ? parent.secondary->kr : parent.secondary->kt;
    EXPECT_NEAR(n.start.weight, parent.start.weight * parent.result.attenuation * k, 1e-15);
    ++checked;
    if (n.result.weight_cut) {
      ++cut;
      EXPECT_LT(n.start.weight, threshold);
      EXPECT_EQ(n.result.color, hall.ambient);  // as at the depth limit
      EXPECT_FALSE(n.surface);                  // not traced
    } else if (!n.result.depth_limit) {
      EXPECT_GE(n.start.weight, threshold);
    }
  }
  EXPECT_GT(cut, 0);
  EXPECT_GT(checked, 100);
}

TEST(adaptive_depth, zero_turns_it_off) {
  const Scene hall = load("scenes/hall-of-mirrors.json");
  RayTree tree;
  rays_of_pixel(hall, hall_options(8, 0.0), 160, 120, &tree);
  for (const RayNode& n : tree.rays) EXPECT_FALSE(n.result.weight_cut) << n.id;
}

TEST(adaptive_depth, the_showcase_changes_by_less_than_the_threshold) {
  if (!std::filesystem::exists("/usr/share/glmark2/models/bunny.obj"))
    GTEST_SKIP() << "the showcase's bunny (glmark2-data) is not installed";
  const Scene scene = load("scenes/showcase.json", 120, 90);
  RenderOptions off, on;
  off.min_weight = 0.0;
  off.depth = on.depth = 12;
  off.threads = on.threads = 2;
  const auto accel = make_accelerator(scene, on);
  const TextureSampler textures(scene, on.texture_filter);
  const Image a = render_image(scene, *accel, off, textures);
  const Image b = render_image(scene, *accel, on, textures);
  double worst = 0.0;
  int changed = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Color d = glm::abs(a.at(x, y) - b.at(x, y));
      worst = std::max({worst, d.r, d.g, d.b});
      if (d != Color(0.0)) ++changed;
    }
  }
  EXPECT_LE(worst, on.min_weight);
  EXPECT_GT(changed, 0);  // the cut did cut something: the test can fail
}

}  // namespace
}  // namespace raystep
