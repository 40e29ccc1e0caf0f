// Lesson 6's checks: the reference image, stage shadows without feelers = stage shading, the
// pixel the README traces, and the exercise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <set>

#include "lessons/exercises.hpp"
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

using TransmittanceFn = std::function<std::optional<double>(const Scene&, TransparencyModel,
                                                            const std::vector<uint32_t>&, const Vec3&)>;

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

// One feeler the tracer really cast, and what it let through.
struct Feeler {
  TransparencyModel model;
  int x, y, light;
  Vec3 direction;
  std::vector<uint32_t> blockers;
  double transmittance;
};

// The feelers of the primary rays of every 4th pixel of the lesson's scene, in both models.
const std::vector<Feeler>& feelers() {
  static const std::vector<Feeler> all = [] {
    std::vector<Feeler> out;
    const Scene& scene = lesson_scene();
    for (TransparencyModel model : {TransparencyModel::refraction, TransparencyModel::simple}) {
      RenderOptions options;
      options.stage = Stage::shadows;
      options.transparency = model;
      const auto accel = make_accelerator(scene, options);
      for (int y = 0; y < scene.camera.height; y += 4) {
        for (int x = 0; x < scene.camera.width; x += 4) {
          const RayTree tree = trace_pixel(scene, options, *accel, x + 0.5, y + 0.5);
          for (const auto& l : tree.root().lights) {
            if (l.feeler < 0) continue;
            out.push_back({model, x, y, l.light, tree.rays[l.feeler].start.ray.direction, l.blockers,
                           l.transmittance.r});
          }
        }
      }
    }
    return out;
  }();
  return all;
}

std::string blocker_names(const Scene& scene, const std::vector<uint32_t>& blockers) {
  std::set<std::string> names;
  for (uint32_t b : blockers) names.insert(scene.objects[scene.triangles[b].object].name);
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "nothing" : s;
}

// The check: "" when `fn` gives what the engine's feelers let through, else the first miss.
std::string first_wrong_feeler(const TransmittanceFn& fn) {
  const Scene& scene = lesson_scene();
  for (const Feeler& f : feelers()) {
    const auto got = fn(scene, f.model, f.blockers, f.direction);
    if (!got || !(std::abs(*got - f.transmittance) <= 1e-12)) {
      char buffer[300];
      std::snprintf(buffer, sizeof buffer,
                    "pixel (%d, %d), light %d, %s model: the feeler crossed %zu triangle(s) of %s: "
                    "expected %.4f, got ",
                    f.x, f.y, f.light, f.model == TransparencyModel::simple ? "simple" : "refraction",
                    f.blockers.size(), blocker_names(scene, f.blockers).c_str(), f.transmittance);
      std::string message = buffer;
      if (!got) return message + "nothing";
      std::snprintf(buffer, sizeof buffer, "%.4f", *got);
      return message + buffer;
    }
  }
  return "";
}

TEST(lesson_06_exercise, matches_the_engine) {
  if (!lessons::feeler_transmittance(lesson_scene(), TransparencyModel::refraction, {}, Vec3{0, 1, 0})) {
    GTEST_SKIP() << "exercise not done yet: complete lessons/06-shadows/exercise.cpp";
  }
  EXPECT_EQ(first_wrong_feeler(lessons::feeler_transmittance), "");
}

TEST(lesson_06_exercise, checker_accepts_the_engine_and_rejects_black_glass_shadows) {
  // The feelers must include every case: unblocked, opaque, and through glass.
  int open = 0, dark = 0, glass = 0;
  for (const Feeler& f : feelers()) {
    if (f.blockers.empty()) ++open;
    else if (f.transmittance == 0.0) ++dark;
    else ++glass;
  }
  EXPECT_GT(open, 0);
  EXPECT_GT(dark, 0);
  EXPECT_GT(glass, 0);
  EXPECT_EQ(first_wrong_feeler([](const Scene& scene, TransparencyModel model, const std::vector<uint32_t>& blockers,
                                  const Vec3& direction) {
              double t = 1.0;
              for (uint32_t b : blockers) t *= surface_transmission(scene, model, b, direction);
              return std::optional<double>(t);
            }), "");
  // The classic mistake: a shadow test that stops at the first blocker, whatever it is made of,
  // so glass casts as black a shadow as the crate.
  const std::string wrong = first_wrong_feeler([](const Scene&, TransparencyModel, const std::vector<uint32_t>& blockers,
                                                  const Vec3&) {
    return std::optional<double>(blockers.empty() ? 1.0 : 0.0);
  });
  EXPECT_NE(wrong.find("triangle(s) of glass ball: expected 0."), std::string::npos) << wrong;
  EXPECT_NE(wrong.find("got 0.0000"), std::string::npos) << wrong;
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
