// The ray tree must tell the truth: its root is the rendered pixel, bit for bit, and every
// node's recorded terms add up to its colour.
#include "trace/ray_tree.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"
#include "support/small_showcase.hpp"

namespace raystep {
namespace {

const Scene& showcase() { return test::small_showcase(); }

// Pixels of the 100x75 showcase: the glass ball, the mirror ball, the bunny, the floor, the sky,
// the crate's edge.
const std::vector<std::pair<int, int>> kPixels = {{84, 45}, {21, 35}, {50, 33},
                                                  {50, 70}, {50, 5},  {28, 40}};

void expect_terms_add_up(const RayTree& tree, Stage stage) {
  for (const RayNode& n : tree.rays) {
    if (n.start.kind == RayKind::shadow) {
      // A feeler's "colour" is the transmittance it brought back.
      for (const auto& l : tree.rays[n.start.parent].lights) {
        if (l.feeler == n.id) {
          EXPECT_EQ(l.transmittance, n.result.color);
        }
      }
      continue;
    }
    const RayResult& r = n.result;
    if (!r.hit || r.depth_limit || !at_least(stage, Stage::reflection)) continue;
    const Color sum = r.attenuation * (r.local + r.reflected + r.transmitted);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sum[k], r.color[k], 1e-12) << "ray " << n.id;
    if (at_least(stage, Stage::shading)) {
      Color local = r.ambient;
      for (const auto& l : n.lights) local += l.diffuse + l.specular;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(local[k], r.local[k], 1e-12) << "ray " << n.id;
    }
    // Each child's colour enters its parent through Kr or Kt.
    for (int c : n.children) {
      const RayNode& child = tree.rays[c];
      if (child.start.kind == RayKind::reflected) {
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(r.reflected[k], n.secondary->kr * child.result.color[k], 1e-12);
      } else if (child.start.kind == RayKind::refracted) {
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(r.transmitted[k], n.secondary->kt * child.result.color[k], 1e-12);
      }
    }
  }
}

class RayTreeStages : public ::testing::TestWithParam<std::tuple<Stage, bool>> {};

TEST_P(RayTreeStages, root_equals_rendered_pixel_and_terms_add_up) {
  const auto [stage, aa] = GetParam();
  RenderOptions options;
  options.stage = stage;
  options.antialias = aa;
  // Brute force (the default of the first two stages) is too slow for the bunny here; every
  // accelerator gives the same image, which tests/accel checks.
  if (stage != Stage::hierarchies) options.accel = AccelKind::bvh;
  const Scene& scene = showcase();
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  const Image image = render_image(scene, *accel, options, textures);
  const Tracer tracer(scene, *accel, options, textures);
  RayTreeRecorder recorder;
  RayCounts counts;
  for (const auto& [x, y] : kPixels) {
    const auto points = Tracer::sample_points(x, y, aa);
    std::array<Color, 4> colors;
    for (int i = 0; i < points.count; ++i) {
      colors[i] = tracer.sample(points.points[i].x, points.points[i].y, counts, &recorder);
      const RayTree tree = recorder.take();
      ASSERT_FALSE(tree.rays.empty());
      EXPECT_EQ(tree.root().result.color, colors[i]);
      EXPECT_EQ(tree.root().start.kind, RayKind::primary);
      expect_terms_add_up(tree, stage);
    }
    const Color value = Tracer::combine(colors.data(), points.count);
    const Color rendered = image.at(x, y);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(static_cast<float>(value[k]), static_cast<float>(rendered[k])) << x << "," << y;
  }
}

INSTANTIATE_TEST_SUITE_P(trace, RayTreeStages,
                         ::testing::Combine(::testing::Values(Stage::primary, Stage::frames,
                                                              Stage::reflection, Stage::refraction,
                                                              Stage::shading, Stage::shadows,
                                                              Stage::hierarchies),
                                            ::testing::Bool()));

TEST(trace_recorder, keeps_each_sphere_test_in_four_bytes_with_its_id_and_hit) {
  // The largest id the file format allows (every index is below 2^31) and both answers.
  RayTreeRecorder recorder;
  RayStart start;
  recorder.begin_ray(start);
  recorder.sphere_tested(0x7fffffffu, true);
  recorder.sphere_tested(0, false);
  recorder.sphere_tested(12345, true);
  const RayTree tree = recorder.take();
  const auto& tested = tree.root().spheres_tested;
  ASSERT_EQ(tested.size(), 3u);
  EXPECT_EQ(tested[0].first, 0x7fffffffu);
  EXPECT_TRUE(tested[0].second);
  EXPECT_EQ(tested[1].first, 0u);
  EXPECT_FALSE(tested[1].second);
  EXPECT_EQ(tested[2].first, 12345u);
  EXPECT_TRUE(tested[2].second);
  EXPECT_EQ(sizeof(tested[0]), 4u);
  EXPECT_NE(tested[0], tested[2]);
}

TEST(trace_recorder, records_every_kind_of_ray_and_the_spheres_tested) {
  RenderOptions options;
  options.stage = Stage::hierarchies;
  const Scene& scene = showcase();
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  const Tracer tracer(scene, *accel, options, textures);
  RayTreeRecorder recorder;
  RayCounts counts;
  tracer.sample(84.5, 45.5, counts,
                &recorder);  // the glass ball: reflected, refracted, shadow rays
  const RayTree tree = recorder.take();
  std::set<RayKind> kinds;
  for (const auto& n : tree.rays) kinds.insert(n.start.kind);
  EXPECT_EQ(kinds.size(), 4u);
  EXPECT_FALSE(tree.root().spheres_tested.empty());
  EXPECT_GT(tree.root().triangles_tested, 0u);
  ASSERT_TRUE(tree.root().secondary.has_value());
  EXPECT_TRUE(tree.root().secondary->fresnel.has_value());
  EXPECT_NEAR(tree.root().secondary->kr + tree.root().secondary->kt, tree.root().secondary->part,
              1e-12);
}

// The command: a file that validates against the schema, whose values equal an EXR render's.
TEST(trace_command, output_validates_and_equals_the_render) {
  const std::string dir = test::output_dir("trace_command");
  const std::string scene = test::source_path("lessons/01-primary-rays/scene.json");
  const std::string common = " --stage shadows --width 64 --height 48 --aa";
  auto r = test::run_command(test::bin_path("raystep") + " render " + scene + common + " -q -o " +
                             dir + "/image.exr");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(test::bin_path("raystep") + " trace " + scene + common +
                        " --pixel 10,40 --pixel 30,20 --region 0,0,2,1 -o " + dir + "/tree.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("8 pixel(s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bytes"), std::string::npos) << r.output;
  r = test::run_command("/usr/bin/python3 " + test::source_path("tests/support/validate_json.py") +
                        " " + test::source_path("docs/ray-tree.schema.json") + " " + dir +
                        "/tree.json");
  EXPECT_EQ(r.exit_code, 0) << r.output;

  const Image image = read_image(dir + "/image.exr");
  std::ifstream in(dir + "/tree.json");
  const auto doc = nlohmann::json::parse(in);
  ASSERT_EQ(doc["pixels"].size(), 8u);
  for (const auto& p : doc["pixels"]) {
    const int x = p["pixel"][0], y = p["pixel"][1];
    EXPECT_EQ(p["samples"].size(), 4u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(p["value"][k].get<float>(), static_cast<float>(image.at(x, y)[k])) << x << "," << y;
    }
  }
}

TEST(trace_command, pixel_outside_the_image_is_an_error) {
  const std::string dir = test::output_dir("trace_outside");
  const auto r = test::run_command(test::bin_path("raystep") + " trace " +
                                   test::source_path("lessons/01-primary-rays/scene.json") +
                                   " --pixel 320,10 -o " + dir + "/tree.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--pixel 320,10"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("320x240"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace raystep
