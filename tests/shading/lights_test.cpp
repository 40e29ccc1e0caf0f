// SPEC 1, the three kinds of light: omni (everywhere), spot (a hard-edged cone of half-angle
// Lim about Dir) and spot with falloff (1 - angle / Lim inside the cone). First spot_factor()
// on its own, then rendered: a spot pointing straight down from height h lights a disc of
// radius h tan(Lim) on the plane below.
#include "shading/lights.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shading/analytic_scene.hpp"
#include "support/random.hpp"

namespace raystep {
namespace {

using test::random_unit;

// A point seen from the light at `angle` from its axis, `distance` away.
Vec3 point_at(const Light& l, const Vec3& side, double angle, double distance) {
  return l.position + distance * (std::cos(angle) * l.direction + std::sin(angle) * side);
}

// A unit vector perpendicular to d.
Vec3 perpendicular(const Vec3& d, std::mt19937_64& rng) {
  for (;;) {
    const Vec3 r = random_unit(rng);
    const Vec3 p = r - glm::dot(r, d) * d;
    if (glm::length(p) > 1e-3) return glm::normalize(p);
  }
}

TEST(shading_lights, OmniShinesEverywhere) {
  Light l;
  l.type = LightType::omni;
  l.position = {1.0, 2.0, 3.0};
  std::mt19937_64 rng(1);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(spot_factor(l, l.position + 5.0 * random_unit(rng)), 1.0);
}

TEST(shading_lights, HardSpotIsOneInsideZeroOutside) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 1000; ++k) {
    Light l;
    l.type = LightType::spot;
    l.position = 3.0 * random_unit(rng);
    l.direction = random_unit(rng);
    l.cone = std::uniform_real_distribution<double>(0.05, M_PI / 2)(rng);
    const Vec3 side = perpendicular(l.direction, rng);
    ASSERT_EQ(spot_factor(l, point_at(l, side, 0.0, 2.0)), 1.0) << k;            // on the axis
    ASSERT_EQ(spot_factor(l, point_at(l, side, l.cone - 1e-7, 2.0)), 1.0) << k;  // just inside
    ASSERT_EQ(spot_factor(l, point_at(l, side, l.cone + 1e-7, 2.0)), 0.0) << k;  // just outside
    ASSERT_EQ(spot_factor(l, point_at(l, side, M_PI, 2.0)), 0.0) << k;           // behind the spot
  }
}

TEST(shading_lights, FalloffIsLinearInTheAngle) {
  std::mt19937_64 rng(12);
  for (int k = 0; k < 1000; ++k) {
    Light l;
    l.type = LightType::spot_falloff;
    l.position = 3.0 * random_unit(rng);
    l.direction = random_unit(rng);
    l.cone = std::uniform_real_distribution<double>(0.1, M_PI / 2)(rng);
    const Vec3 side = perpendicular(l.direction, rng);
    // Full on the axis (to 1e-6: the angle comes from acos of a dot product that rounds to
    // just below 1, and acos turns 1e-16 into 1.5e-8 rad near 0, i.e. 1.5e-7 of a 0.1 cone).
    ASSERT_NEAR(spot_factor(l, point_at(l, side, 0.0, 2.0)), 1.0, 1e-6) << k;
    // Half way out: half the light.
    ASSERT_NEAR(spot_factor(l, point_at(l, side, 0.5 * l.cone, 2.0)), 0.5, 1e-12) << k;
    const double a = std::uniform_real_distribution<double>(0.02, l.cone)(rng);
    ASSERT_NEAR(spot_factor(l, point_at(l, side, a, 4.0)), 1.0 - a / l.cone, 1e-12) << k;
    // Falls to (almost) 0 at the edge, and is 0 beyond it.
    ASSERT_NEAR(spot_factor(l, point_at(l, side, l.cone - 1e-7, 2.0)), 1e-7 / l.cone, 1e-12) << k;
    ASSERT_EQ(spot_factor(l, point_at(l, side, l.cone + 1e-7, 2.0)), 0.0) << k;
  }
}

// A spot at height h above the origin pointing straight down, cone 30 degrees; the camera
// at height 10 looks down on the plane (64 x 48 pixels over 10 x 7.5 units: a pixel is
// 0.15625 units of ground).
constexpr double kSpotHeight = 4.0;
constexpr double kConeDegrees = 30.0;
constexpr double kPixel = 10.0 / 64.0;
const Color kIntensity{1.0, 0.7, 0.4};

Scene spot_scene(const std::string& type) {
  test::PlaneScene ps;
  ps.lights =
      test::spot_json(type, {0.0, kSpotHeight, 0.0}, {0.0, -1.0, 0.0}, kConeDegrees, kIntensity);
  return ps.build();
}

TEST(shading_lights, HardSpotLightsADiscOfRadiusHTanLim) {
  const Scene scene = spot_scene("spot");
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_NEAR(scene.lights[0].cone, kConeDegrees * M_PI / 180.0, 1e-15);      // degrees in the file
  const double radius = kSpotHeight * std::tan(kConeDegrees * M_PI / 180.0);  // 2.309
  for (Stage stage : {Stage::shading, Stage::shadows}) {
    SCOPED_TRACE(stage_name(stage));
    RenderOptions o;
    o.stage = stage;
    o.threads = 2;
    const Image image = test::render(scene, o);
    double lit_max = 0.0, dark_min = 1e9;
    int lit = 0, dark = 0, wrong = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const Vec3 p = test::ground_point(scene, x, y);
        const double r = std::hypot(p.x, p.z);
        const Color got = image.at(x, y);
        const bool is_lit = got.r > 0.0;
        if (is_lit)
          lit_max = std::max(lit_max, r), ++lit;
        else
          dark_min = std::min(dark_min, r), ++dark;
        // Inside: the full diffuse term Kd I cos(theta); outside: black (no ambient light).
        const Color inside = 0.8 * kIntensity * glm::normalize(Vec3(0.0, kSpotHeight, 0.0) - p).y;
        if (std::abs(r - radius) < kPixel) continue;  // the edge pixels may go either way
        const Color want = r < radius ? inside : Color(0.0);
        if (!test::near_rel(got, want, 1e-6) && ++wrong <= 5)
          ADD_FAILURE() << "pixel " << x << ", " << y << " at r = " << r << ": " << test::str(got)
                        << " expected " << test::str(want);
      }
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(lit, 500);  // the disc covers pi 2.31^2 / 0.156^2 ~ 690 pixels
    EXPECT_GT(dark, 1500);
    // The edge of the lit disc is at h tan(Lim), within a pixel.
    EXPECT_LE(lit_max, radius + 1e-9);
    EXPECT_GT(lit_max, radius - kPixel);
    EXPECT_GE(dark_min, radius - 1e-9);
    EXPECT_LT(dark_min, radius + kPixel);
  }
}

TEST(shading_lights, FalloffSpotRendered) {
  const Scene scene = spot_scene("spot_falloff");
  RenderOptions o;
  o.stage = Stage::shadows;
  o.threads = 2;
  const Image image = test::render(scene, o);
  const double lim = kConeDegrees * M_PI / 180.0;
  const Vec3 light{0.0, kSpotHeight, 0.0};
  const int off = test::count_pixels_off(scene, image, [&](int, int, const Vec3& p) {
    const Vec3 to_p = p - light;
    const double angle = std::atan2(std::hypot(to_p.x, to_p.z), -to_p.y);  // from the axis (0,-1,0)
    const double f = angle > lim ? 0.0 : 1.0 - angle / lim;
    return 0.8 * kIntensity * glm::normalize(light - p).y * f;
  });
  EXPECT_EQ(off, 0);
  // Not all black, not all one value: the falloff shows.
  EXPECT_GT(image.at(32, 24).r, 0.7);
  EXPECT_EQ(image.at(0, 0).r, 0.0);
}

}  // namespace
}  // namespace raystep
