// Lesson 2's checks: the reference image, stage frames = stage primary, and the exercise.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "geometry/triangle_frame.hpp"
#include "lessons/exercises.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

using InsideFn = std::function<std::optional<bool>(const Vec3&, const Vec3&, const Vec3&)>;

// The engine's answer: the frame test hits (z > 0 and not edge-on), or the 2-D part says so.
bool engine_inside(const Vec3& a, const Vec3& b, const Vec3& c) {
  // Lift the triangle to z = 1 so that only the 2-D question decides the engine's answer.
  const Vec3 a1{a.x, a.y, 1}, b1{b.x, b.y, 1}, c1{c.x, c.y, 1};
  return intersect_triangle_in_frame(a1, b1, c1).has_value();
}

std::string first_disagreement(const InsideFn& fn) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<Vec3, 3>> cases;
  for (int k = 0; k < 20000; ++k) cases.push_back({Vec3{u(rng), u(rng), 1}, Vec3{u(rng), u(rng), 1}, Vec3{u(rng), u(rng), 1}});
  // Exact ties: an edge or a vertex through the origin.
  cases.push_back({Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{0, 1, 1}});
  cases.push_back({Vec3{-1, 0, 1}, Vec3{1, 0, 1}, Vec3{0, 1, 1}});
  cases.push_back({Vec3{-1, 0, 1}, Vec3{0, -1, 1}, Vec3{1, 0, 1}});
  cases.push_back({Vec3{1, 0, 1}, Vec3{-1, 0, 1}, Vec3{0, 1, 1}});
  for (const auto& t : cases) {
    const bool expected = engine_inside(t[0], t[1], t[2]);
    const auto got = fn(t[0], t[1], t[2]);
    if (!got || *got != expected) {
      char buffer[240];
      std::snprintf(buffer, sizeof buffer, "triangle a=(%g, %g, %g) b=(%g, %g, %g) c=(%g, %g, %g): expected %s, got %s",
                    t[0].x, t[0].y, t[0].z, t[1].x, t[1].y, t[1].z, t[2].x, t[2].y, t[2].z,
                    expected ? "inside" : "outside", !got ? "nothing" : *got ? "inside" : "outside");
      return buffer;
    }
  }
  return "";
}

TEST(lesson_02_exercise, matches_the_engine) {
  if (!lessons::origin_inside_triangle(Vec3{0, 0, 1}, Vec3{1, 0, 1}, Vec3{0, 1, 1})) {
    GTEST_SKIP() << "exercise not done yet: complete lessons/02-local-frames/exercise.cpp";
  }
  EXPECT_EQ(first_disagreement(lessons::origin_inside_triangle), "");
}

TEST(lesson_02_exercise, checker_accepts_the_engine_and_rejects_strict_inequalities) {
  EXPECT_EQ(first_disagreement([](const Vec3& a, const Vec3& b, const Vec3& c) {
              return std::optional<bool>(engine_inside(a, b, c));
            }), "");
  const std::string wrong = first_disagreement([](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double e1 = a.x * b.y - a.y * b.x, e2 = b.x * c.y - b.y * c.x, e3 = c.x * a.y - c.y * a.x;
    return std::optional<bool>((e1 > 0 && e2 > 0 && e3 > 0) || (e1 < 0 && e2 < 0 && e3 < 0));
  });
  EXPECT_NE(wrong.find("expected inside, got outside"), std::string::npos) << wrong;
}

TEST(lesson_02, reference_image_and_frames_equal_primary) {
  RenderOptions options;
  options.stage = Stage::frames;
  const Image frames = test::render_scene_file("lessons/02-local-frames/scene.json", options);
  options.stage = Stage::primary;
  const Image primary = test::render_scene_file("lessons/02-local-frames/scene.json", options);
  const std::string dir = test::output_dir("lesson_02");
  const auto same = test::compare_images(frames, primary, 0.0, dir + "/frames-vs-primary.png");
  EXPECT_EQ(same.pixels_over, 0) << "stage frames must equal stage primary pixel for pixel";
  const Image reference = read_image(test::source_path("lessons/02-local-frames/reference.png"));
  const auto d = test::compare_images(frames, reference, 1.5 / 255, dir + "/difference.png");
  ASSERT_TRUE(d.same_size);
  EXPECT_EQ(d.pixels_over, 0) << "largest difference " << d.largest;
}

}  // namespace
}  // namespace raystep
