// Stages that must not change the picture (docs/stages.md). Lesson 2 replaces the world-space
// triangle test by the test in the ray frame: a different method for the same question, so the
// image at stage `frames` equals the image at stage `primary` pixel for pixel. And anti-aliasing
// (SPEC 2) is exactly the mean of four rays through (i +- 0.25, j +- 0.25).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

// The lesson-1 scene at 80x60 (small, so the brute-force search stays quick).
Scene lesson_scene() {
  SceneDescription d =
      load_scene_description(test::source_path("lessons/01-primary-rays/scene.json"));
  d.camera.width = 80;
  d.camera.height = 60;
  return build_scene(d);
}

Image render(const Scene& scene, const RenderOptions& options) {
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  RenderStats stats;
  Image image = render_image(scene, *accel, options, textures, &stats);
  EXPECT_TRUE(stats.bad_pixels.empty());
  return image;
}

using test::count_different;

class StageEquality : public ::testing::Test {
 protected:
  const Scene scene = lesson_scene();
  RenderOptions options_at(Stage s) const {
    RenderOptions o;
    o.stage = s;
    o.threads = 2;
    return o;
  }
};

TEST_F(StageEquality, FramesEqualsPrimaryPixelForPixel) {
  const Image primary = render(scene, options_at(Stage::primary));
  const Image frames = render(scene, options_at(Stage::frames));
  ASSERT_EQ(primary.width(), 80);
  ASSERT_EQ(primary.height(), 60);
  ASSERT_EQ(frames.width(), 80);
  ASSERT_EQ(frames.height(), 60);
  EXPECT_EQ(count_different(primary, frames), 0);

  // Not trivially equal: the picture has the sky and several objects' colours in it.
  int sky = 0;
  for (int y = 0; y < primary.height(); ++y)
    for (int x = 0; x < primary.width(); ++x)
      sky += primary.at(x, y) == Color(glm::vec3(scene.background));
  EXPECT_GT(sky, 0);
  EXPECT_LT(sky, primary.width() * primary.height());
}

TEST_F(StageEquality, AntialiasingIsTheMeanOfFourSubSamples) {
  for (Stage stage : {Stage::primary, Stage::frames, Stage::shadows}) {
    SCOPED_TRACE(std::string(stage_name(stage)));
    RenderOptions plain = options_at(stage), aa = options_at(stage);
    aa.antialias = true;
    const Image without = render(scene, plain);
    const Image with = render(scene, aa);
    // Edges are smoothed, so some pixels change (and most, inside flat areas, do not).
    const int changed = count_different(without, with);
    EXPECT_GT(changed, 0);
    EXPECT_LT(changed, with.width() * with.height());

    // Each pixel is the mean of Tracer::sample at the four sub-pixel points.
    const auto accel = make_accelerator(scene, aa);
    const TextureSampler textures(scene, aa.texture_filter);
    const Tracer tracer(scene, *accel, aa, textures);
    RayCounts counts;
    int wrong = 0;
    for (int y = 0; y < with.height(); ++y) {
      for (int x = 0; x < with.width(); ++x) {
        Color sum(0.0);
        for (double dy : {-0.25, 0.25})
          for (double dx : {-0.25, 0.25}) sum += tracer.sample(x + 0.5 + dx, y + 0.5 + dy, counts);
        const Color mean = sum / 4.0;
        const Color got = with.at(x, y);
        // The image stores floats: equal to within float rounding.
        if (glm::length(got - mean) > 1e-6 && ++wrong <= 5) {
          ADD_FAILURE() << "pixel " << x << ", " << y << ": image " << got.r << " " << got.g << " "
                        << got.b << ", mean of samples " << mean.r << " " << mean.g << " "
                        << mean.b;
        }
      }
    }
    EXPECT_EQ(wrong, 0);
    // Four primary rays per pixel were traced.
    EXPECT_EQ(counts.by_kind[static_cast<int>(RayKind::primary)],
              uint64_t(4) * with.width() * with.height());
  }
}

}  // namespace
}  // namespace raystep
