// Lesson 5's checks: the reference image, the pixel the README traces, and the exercise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "lessons/exercises.hpp"
#include "optics/reflect.hpp"
#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "shading/whitted.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"
#include "trace/ray_tree.hpp"

namespace raystep {
namespace {

constexpr const char* kScene = "lessons/05-shading/scene.json";

using TermsFn = std::function<std::optional<Color>(const Material&, const Color&, const Vec3&, const Vec3&,
                                                   const Vec3&, const Color&)>;

struct Case {
  Material m;
  Color c, arriving;
  Vec3 n, mirror, to_light;
};

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    if (glm::length(v) > 1e-3) return glm::normalize(v);
  }
}

// As the tracer calls it: in the ray frame, the view ray is +Z, the normal faces it (n.z < 0)
// and the mirror direction is reflect_in_frame(n). The light is anywhere, in front of the
// surface or behind it. First a light straight along the mirror direction, then random cases.
std::vector<Case> cases() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Case> out;
  for (int k = 0; k < 20000; ++k) {
    Case c;
    c.m.ka = 0.2 * u(rng);
    c.m.kd = (1.0 - c.m.ka) * u(rng);
    c.m.ks = 1.0 - c.m.ka - c.m.kd;
    c.m.phong = 1.0 + 199.0 * u(rng);
    c.c = {u(rng), u(rng), u(rng)};
    c.arriving = {u(rng), u(rng), u(rng)};
    c.n = random_unit(rng);
    if (c.n.z > 0.0) c.n = -c.n;
    c.mirror = reflect_in_frame(c.n);
    c.to_light = k == 0 ? c.mirror : random_unit(rng);
    out.push_back(c);
  }
  return out;
}

std::string str(const Color& c) {
  char buffer[80];
  std::snprintf(buffer, sizeof buffer, "(%.3f, %.3f, %.3f)", c.r + 0.0, c.g + 0.0, c.b + 0.0);
  return buffer;
}

// The check: "" when `fn` gives the engine's diffuse + specular in every case, else the first
// difference.
std::string first_wrong_case(const TermsFn& fn) {
  static const std::vector<Case> all = cases();
  for (size_t k = 0; k < all.size(); ++k) {
    const Case& c = all[k];
    const LightTerms t = light_terms(c.m, c.c, c.n, c.mirror, c.to_light, c.arriving);
    const Color expected = t.diffuse + t.specular;
    const auto got = fn(c.m, c.c, c.n, c.mirror, c.to_light, c.arriving);
    if (!got || !(glm::length(*got - expected) <= 1e-12 * (1.0 + glm::length(expected)))) {
      char buffer[200];
      std::snprintf(buffer, sizeof buffer, "case %zu (kd %.2f, ks %.2f, p %.1f, N.L = %.3f, cos(alpha) = %.3f): ",
                    k, c.m.kd, c.m.ks, c.m.phong, glm::dot(c.n, c.to_light), glm::dot(c.mirror, c.to_light));
      std::string message = buffer;
      if (glm::dot(c.n, c.to_light) <= 0.0) message += "the light is behind the surface: ";
      return message + "expected " + str(expected) + ", got " + (got ? str(*got) : std::string("nothing"));
    }
  }
  return "";
}

TEST(lesson_05_exercise, matches_the_engine) {
  const Material m;
  if (!lessons::diffuse_plus_specular(m, Color(1.0), Vec3{0, 0, -1}, Vec3{0, 0, -1}, Vec3{0, 0, -1}, Color(1.0))) {
    GTEST_SKIP() << "exercise not done yet: complete lessons/05-shading/exercise.cpp";
  }
  EXPECT_EQ(first_wrong_case(lessons::diffuse_plus_specular), "");
}

TEST(lesson_05_exercise, checker_accepts_the_engine_and_rejects_light_from_behind) {
  EXPECT_EQ(first_wrong_case([](const Material& m, const Color& c, const Vec3& n, const Vec3& mirror,
                                const Vec3& l, const Color& i) {
              const LightTerms t = light_terms(m, c, n, mirror, l, i);
              return std::optional<Color>(t.diffuse + t.specular);
            }), "");
  // The classic mistake: N.L not clamped, so a light behind the surface takes light away.
  const std::string wrong = first_wrong_case([](const Material& m, const Color& c, const Vec3& n,
                                                const Vec3& mirror, const Vec3& l, const Color& i) {
    const double cos_alpha = std::max(0.0, glm::dot(mirror, l));
    return std::optional<Color>(m.kd * c * i * glm::dot(n, l) + m.ks * i * std::pow(cos_alpha, m.phong));
  });
  EXPECT_NE(wrong.find("the light is behind the surface: expected (0.000, 0.000, 0.000), got (-"),
            std::string::npos) << wrong;
}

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
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  const Tracer tracer(scene, *accel, options, textures);
  RayTreeRecorder recorder;
  RayCounts counts;
  tracer.sample(205.5, 106.5, counts, &recorder);
  const RayTree tree = recorder.take();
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
