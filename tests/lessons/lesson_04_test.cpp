// Lesson 4's checks: the reference image, the pixel the README traces (a Fresnel split and
// total internal reflection), and the exercise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "lessons/exercises.hpp"
#include "optics/fresnel.hpp"
#include "optics/refract.hpp"
#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"
#include "trace/ray_tree.hpp"

namespace raystep {
namespace {

constexpr const char* kScene = "lessons/04-refraction/scene.json";

using FresnelFn = std::function<std::optional<double>(double, double, double)>;

// The engine's answer, the way the tracer reaches it: refract() an incident ray at the angle
// whose cosine is cos1 against the normal (0, 0, 1); no refracted ray means total internal
// reflection, where everything is reflected (Kr = Part, SPEC 4).
double engine_fresnel(double n1, double n2, double cos1) {
  const double sin1 = std::sqrt(std::max(0.0, 1.0 - cos1 * cos1));
  const auto t = refract(Vec3{sin1, 0.0, -cos1}, Vec3{0.0, 0.0, 1.0}, n1, n2);
  if (!t) return 1.0;
  return fresnel_unpolarised(n1, n2, t->cos_incident, t->cos_transmitted);
}

struct Case {
  double n1, n2, cos1;
};

// A few landmarks first (air to glass head on, at 45 and at 85 degrees; glass to air at 30
// degrees and at 60, beyond the critical angle of 41.8), then air to glass, glass to air,
// water, diamond and glass to water at angles from normal incidence to grazing, then random
// indices and angles.
std::vector<Case> cases() {
  const double deg = M_PI / 180.0;
  std::vector<Case> out = {{1.0, 1.5, 1.0}, {1.0, 1.5, std::cos(45 * deg)}, {1.5, 1.0, std::cos(30 * deg)},
                           {1.5, 1.0, std::cos(60 * deg)}, {1.0, 1.5, std::cos(85 * deg)}};
  const double pairs[][2] = {{1.0, 1.5}, {1.5, 1.0}, {1.0, 1.33}, {1.33, 1.0}, {1.0, 2.42},
                             {2.42, 1.0}, {1.5, 1.33}, {1.33, 1.5}, {1.0, 1.0}};
  for (const auto& p : pairs)
    for (int k = 0; k < 100; ++k) out.push_back({p[0], p[1], 1.0 - k * 0.0099});
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> index(1.0, 2.5), cosine(1e-3, 1.0);
  for (int k = 0; k < 10000; ++k) out.push_back({index(rng), index(rng), cosine(rng)});
  return out;
}

// F as a student reads it: exactly 1 only on total internal reflection (cos1 > 0 here).
std::string describe(double f) {
  if (f == 1.0) return "F = 1 (total internal reflection)";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "F = %.4f", f);
  return buffer;
}

// The check: "" when `fn` gives the engine's F in every case, else the first difference.
std::string first_wrong_case(const FresnelFn& fn) {
  static const std::vector<Case> all = cases();
  for (const Case& c : all) {
    const double expected = engine_fresnel(c.n1, c.n2, c.cos1);
    const auto got = fn(c.n1, c.n2, c.cos1);
    if (!got || !(std::abs(*got - expected) <= 1e-9)) {
      char buffer[200];
      std::snprintf(buffer, sizeof buffer, "n1 = %g, n2 = %g, cos1 = %.4f (%.1f degrees): expected ",
                    c.n1, c.n2, c.cos1, std::acos(c.cos1) * 180.0 / M_PI);
      std::string message = buffer + describe(expected);
      if (!got) return message + ", got nothing";
      message += ", got " + describe(*got);
      if (std::abs(*got - expected) < 5e-5) {
        std::snprintf(buffer, sizeof buffer, " (they differ by %.1e)", *got - expected);
        message += buffer;
      }
      return message;
    }
  }
  return "";
}

TEST(lesson_04_exercise, matches_the_engine) {
  if (!lessons::fresnel_reflectance(1.0, 1.5, 1.0)) {
    GTEST_SKIP() << "exercise not done yet: complete lessons/04-refraction/exercise.cpp";
  }
  EXPECT_EQ(first_wrong_case(lessons::fresnel_reflectance), "");
}

TEST(lesson_04_exercise, checker_accepts_the_engine_and_rejects_swapped_indices) {
  EXPECT_EQ(first_wrong_case([](double n1, double n2, double cos1) {
              return std::optional<double>(engine_fresnel(n1, n2, cos1));
            }), "");
  // The classic mistake: eta = n2 / n1 in Snell's law ("which index goes where"). From air
  // into glass it finds total internal reflection that does not exist.
  const std::string wrong = first_wrong_case([](double n1, double n2, double cos1) {
    const double sin2_sq = (n2 / n1) * (n2 / n1) * (1.0 - cos1 * cos1);
    if (sin2_sq > 1.0) return std::optional<double>(1.0);
    const double cos2 = std::sqrt(1.0 - sin2_sq);
    return std::optional<double>(fresnel_unpolarised(n1, n2, cos1, cos2));
  });
  EXPECT_NE(wrong.find("n1 = 1, n2 = 1.5, cos1 = 0.7071 (45.0 degrees): expected F = 0.0"), std::string::npos)
      << wrong;
  EXPECT_NE(wrong.find("got F = 1 (total internal reflection)"), std::string::npos) << wrong;
}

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
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  const Tracer tracer(scene, *accel, options, textures);
  RayTreeRecorder recorder;
  RayCounts counts;
  tracer.sample(196.5, 110.5, counts, &recorder);
  const RayTree tree = recorder.take();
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
