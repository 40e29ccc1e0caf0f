// Lesson 3's checks: the reference image, the pixel the README traces, and the exercise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>

#include "lessons/exercises.hpp"
#include "optics/reflect.hpp"
#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"
#include "trace/ray_tree.hpp"

namespace raystep {
namespace {

constexpr const char* kScene = "lessons/03-reflection/scene.json";

using ReflectFn = std::function<std::optional<Vec3>(const Vec3&)>;

// The normals the check tries, all in the incident ray's frame: the easy ones first (head on,
// grazing, 45 degrees, both orientations), then random ones, then those that the lesson's own
// primary rays meet.
std::vector<Vec3> normals_to_try() {
  std::vector<Vec3> out = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {0, -1, 0}};
  const double h = std::sqrt(0.5);
  for (const Vec3& n : {Vec3{h, 0, -h}, Vec3{0, h, -h}, Vec3{-h, 0, h}}) out.push_back(n);
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  while (out.size() < 10000) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    if (glm::length(v) > 1e-3) out.push_back(glm::normalize(v));
  }
  const Scene scene = build_scene(load_scene_description(test::source_path(kScene)));
  RenderOptions options;
  options.stage = Stage::reflection;
  const auto accel = make_accelerator(scene, options);
  TraversalCounts counts;
  for (int j = 0; j < scene.camera.height; j += 8) {
    for (int i = 0; i < scene.camera.width; i += 8) {
      const Ray r = scene.camera.ray_through(i + 0.5, j + 0.5);
      const Frame m = Frame::from_ray(r.origin, r.direction);
      if (auto hit = accel->nearest({r, m, std::numeric_limits<double>::infinity()}, counts)) {
        out.push_back(glm::normalize(m.apply_vector(scene.face_normal(hit->triangle))));
      }
    }
  }
  return out;
}

// Prints -0 as 0, so that a message reads the same whichever way a zero was computed.
double z(double x) { return x + 0.0; }

// The check itself: "" when `fn` gives the engine's mirror direction for every normal, else
// the first difference, in the words a student reads.
std::string first_wrong_normal(const ReflectFn& fn) {
  static const std::vector<Vec3> normals = normals_to_try();
  for (const Vec3& n : normals) {
    const Vec3 expected = reflect_in_frame(n);
    const auto got = fn(n);
    if (!got || !(glm::length(*got - expected) <= 1e-12)) {
      char buffer[300];
      std::snprintf(buffer, sizeof buffer, "normal (%.2f, %.2f, %.2f): expected (%.2f, %.2f, %.2f), got (%.2f, %.2f, %.2f)",
                    z(n.x), z(n.y), z(n.z), z(expected.x), z(expected.y), z(expected.z),
                    got ? z(got->x) : NAN, got ? z(got->y) : NAN, got ? z(got->z) : NAN);
      std::string message = buffer;
      if (got && std::abs(glm::length(*got) - 1.0) > 1e-9) {
        std::snprintf(buffer, sizeof buffer, " -- not of unit length (|R| = %.2f)", glm::length(*got));
        message += buffer;
      }
      return message;
    }
  }
  return "";
}

TEST(lesson_03_exercise, matches_the_engine) {
  if (!lessons::reflected_direction_in_frame(Vec3{0, 0, -1})) {
    GTEST_SKIP() << "exercise not done yet: complete lessons/03-reflection/exercise.cpp";
  }
  EXPECT_EQ(first_wrong_normal(lessons::reflected_direction_in_frame), "");
}

TEST(lesson_03_exercise, checker_accepts_the_engine_and_rejects_the_wrong_sign) {
  EXPECT_EQ(first_wrong_normal([](const Vec3& n) { return std::optional<Vec3>(reflect_in_frame(n)); }), "");
  // The classic mistake: R = I + 2 (N.I) N, the normal component doubled instead of reversed.
  const std::string wrong = first_wrong_normal([](const Vec3& n) {
    return std::optional<Vec3>(Vec3{2 * n.x * n.z, 2 * n.y * n.z, 1 + 2 * n.z * n.z});
  });
  EXPECT_NE(wrong.find("normal (0.00, 0.00, -1.00): expected (0.00, 0.00, -1.00), got (0.00, 0.00, 3.00)"),
            std::string::npos) << wrong;
  EXPECT_NE(wrong.find("not of unit length"), std::string::npos) << wrong;
}

TEST(lesson_03, reference_image) {
  RenderOptions options;
  options.stage = Stage::reflection;
  const Image image = test::render_scene_file(kScene, options);
  const Image reference = read_image(test::source_path("lessons/03-reflection/reference.png"));
  const std::string diff = test::output_dir("lesson_03") + "/difference.png";
  const auto d = test::compare_images(image, reference, 1.5 / 255, diff);
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest << "; see " << diff;
}

// What section 5 of the README says about pixel (239, 70): a ray bouncing between the two
// mirrors until the depth limit, each ray's colour 0.2 C + 0.8 x its child's.
TEST(lesson_03, the_traced_pixel_bounces_to_the_depth_limit) {
  const Scene scene = build_scene(load_scene_description(test::source_path(kScene)));
  RenderOptions options;
  options.stage = Stage::reflection;
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  const Tracer tracer(scene, *accel, options, textures);
  RayTreeRecorder recorder;
  RayCounts counts;
  tracer.sample(239.5, 70.5, counts, &recorder);
  const RayTree tree = recorder.take();
  ASSERT_EQ(tree.rays.size(), 6u);
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(tree.rays[k].surface.has_value());
    EXPECT_EQ(scene.objects[tree.rays[k].surface->object].name, k % 2 == 0 ? "back mirror" : "front mirror");
    const Color want = 0.2 * tree.rays[k].surface->color + 0.8 * tree.rays[k + 1].result.color;
    EXPECT_NEAR(glm::length(tree.rays[k].result.color - want), 0.0, 1e-12);
  }
  EXPECT_TRUE(tree.rays[5].result.depth_limit);
  EXPECT_EQ(tree.rays[5].result.color, scene.ambient);
}

}  // namespace
}  // namespace raystep
