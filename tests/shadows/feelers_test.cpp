// SPEC 5, shadows: from each lit point a feeler goes to each light; an opaque triangle on the
// way stops the light, a transparent one multiplies it by its transmission (the original's
// Per2). Checked on the plane of tests/shading/analytic_scene.hpp with the camera at y = 3
// looking down, the light at (1, 10, 0.5) and a pane between them at y = 5 (above the camera,
// so only feelers meet it):
//   simple model:     a pane of kt crossed once (one sheet) passes kt, a closed box (two faces
//                     on the way) kt^2; kt = 0 is opaque: only the ambient term is left;
//   refraction model: a surface passes Part (1 - F), F the Fresnel reflectance entering the
//                     object's index from 1 (docs/scene-format.md): at index 1, F = 0 and a
//                     pane passes Part per surface.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "optics/fresnel.hpp"
#include "optics/refract.hpp"
#include "shading/analytic_scene.hpp"

namespace raystep {
namespace {

const Vec3 kLight{1.0, 10.0, 0.5};
const Color kIntensity{0.9, 0.7, 0.5};
const Color kGround{1.0, 0.8, 0.6};
constexpr double kKa = 0.2, kKd = 0.8;  // ground: Part = 0, no secondary rays

// The pane material: kt = 0.6 for the simple model, and Part = 1 - 0 - 0.2 - 0.2 = 0.6 for
// the refraction model. An opaque one: kt = 0 and Part = 0.
const std::string kGlass =
    R"({ "name": "glass", "color": [1, 1, 1], "ka": 0, "kd": 0.2, "ks": 0.2, "kt": 0.6 })";
const std::string kOpaque =
    R"({ "name": "wall", "color": [1, 1, 1], "ka": 0.2, "kd": 0.6, "ks": 0.2 })";

test::PlaneScene shadow_scene(const Color& ambient, const std::string& objects) {
  test::PlaneScene ps;
  ps.camera_height = 3.0;  // sees 3 x 2.25 units of ground
  ps.ground.color = kGround;
  ps.ground.ka = kKa;
  ps.ground.kd = kKd;
  ps.ambient = ambient;
  ps.lights = test::omni_json(kLight, kIntensity);
  ps.extra_materials = kGlass + ", " + kOpaque;
  ps.extra_objects = objects;
  return ps;
}

RenderOptions options(TransparencyModel model, Stage stage = Stage::shadows, bool shadows = true) {
  RenderOptions o;
  o.stage = stage;
  o.transparency = model;
  o.shadows = shadows;
  o.threads = 2;
  return o;
}

Color unshadowed(const Vec3& p, const Color& ambient) {
  return kKa * ambient * kGround + kKd * kGround * kIntensity * glm::normalize(kLight - p).y;
}

// A box slab (-50..50 across, y from 5 to 5.1) and a single sheet at y = 5.
const std::string kBox = test::box_json("glass", {-50.0, 5.0, -50.0}, {50.0, 5.1, 50.0});
const std::string kSheet = test::sheet_json("glass", 5.0, 50.0);

void expect_transmission(const std::string& objects, TransparencyModel model,
                         const std::function<double(const Vec3&)>& through, const char* what) {
  SCOPED_TRACE(what);
  const Scene scene = shadow_scene(Color(0.0), objects).build();
  const Image shadowed = test::render(scene, options(model));
  const Image open = test::render(scene, options(model, Stage::shadows, false));
  // Against the lighting formula times the transmission...
  EXPECT_EQ(test::count_pixels_off(
                scene, shadowed,
                [&](int, int, const Vec3& p) { return unshadowed(p, Color(0.0)) * through(p); }),
            0);
  // ... and against the same render without feelers, times the transmission.
  int wrong = 0;
  for (int y = 0; y < open.height(); ++y)
    for (int x = 0; x < open.width(); ++x) {
      const Color want = open.at(x, y) * through(test::ground_point(scene, x, y));
      if (!test::near_rel(shadowed.at(x, y), want, 1e-6) && ++wrong <= 3)
        ADD_FAILURE() << "pixel " << x << ", " << y << ": " << test::str(shadowed.at(x, y))
                      << " vs " << test::str(want);
    }
  EXPECT_EQ(wrong, 0);
}

TEST(shadows_feelers, SimpleModelSheetPassesKt) {
  expect_transmission(
      kSheet, TransparencyModel::simple, [](const Vec3&) { return 0.6; }, "sheet");
}

TEST(shadows_feelers, SimpleModelClosedBoxPassesKtSquared) {
  expect_transmission(
      kBox, TransparencyModel::simple, [](const Vec3&) { return 0.6 * 0.6; }, "box");
}

TEST(shadows_feelers, RefractionModelIndexOnePassesPartPerSurface) {
  // Index 1: no boundary, F = 0, each surface passes Part = 0.6.
  expect_transmission(
      test::box_json("glass", {-50.0, 5.0, -50.0}, {50.0, 5.1, 50.0}, 1.0),
      TransparencyModel::refraction, [](const Vec3&) { return 0.36; }, "box n=1");
  expect_transmission(
      test::sheet_json("glass", 5.0, 50.0, 1.0), TransparencyModel::refraction,
      [](const Vec3&) { return 0.6; }, "sheet n=1");
}

TEST(shadows_feelers, RefractionModelGlassPassesPartTimesOneMinusFresnel) {
  // Index 1.5: each horizontal face passes 0.6 (1 - F(cos1)), cos1 the feeler's angle to the
  // vertical (feelers do not bend: both faces are crossed at the same angle).
  auto through = [](const Vec3& p) {
    const Vec3 d = glm::normalize(kLight - p);
    const double cos1 = d.y;
    const auto t = refract(d, {0.0, -1.0, 0.0}, 1.0, 1.5);
    const double per_face = 0.6 * (1.0 - fresnel_unpolarised(1.0, 1.5, cos1, t->cos_transmitted));
    return per_face * per_face;
  };
  expect_transmission(test::box_json("glass", {-50.0, 5.0, -50.0}, {50.0, 5.1, 50.0}, 1.5),
                      TransparencyModel::refraction, through, "box n=1.5");
  // About (0.6 * 0.96)^2 = 0.33: noticeably less than Part^2 = 0.36.
  EXPECT_NEAR(through({1.0, 0.0, 0.5}), 0.576 * 0.576, 1e-12);
}

TEST(shadows_feelers, OpaqueBlockerLeavesOnlyAmbient) {
  const Color ambient{0.3, 0.2, 0.1};
  for (TransparencyModel model : {TransparencyModel::simple, TransparencyModel::refraction}) {
    for (const double index : {1.0, 1.5}) {
      SCOPED_TRACE(testing::Message() << "model " << int(model) << " index " << index);
      const Scene scene = shadow_scene(ambient, test::box_json("wall", {-50.0, 5.0, -50.0},
                                                               {50.0, 5.1, 50.0}, index))
                              .build();
      const Image image = test::render(scene, options(model));
      EXPECT_EQ(test::count_pixels_off(
                    scene, image, [&](int, int, const Vec3&) { return kKa * ambient * kGround; }),
                0);
    }
  }
  // A metal (index above 10000) is opaque to feelers in the refraction model even with Part.
  const Scene metal =
      shadow_scene(ambient, test::box_json("glass", {-50.0, 5.0, -50.0}, {50.0, 5.1, 50.0}, 1e5))
          .build();
  const Image image = test::render(metal, options(TransparencyModel::refraction));
  EXPECT_EQ(test::count_pixels_off(metal, image,
                                   [&](int, int, const Vec3&) { return kKa * ambient * kGround; }),
            0);
}

// Does the segment p -> q meet the axis-aligned box [lo, hi]? (The slab test.)
bool segment_hits_box(const Vec3& p, const Vec3& q, const Vec3& lo, const Vec3& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec3 d = q - p;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (p[k] < lo[k] || p[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - p[k]) / d[k], b = (hi[k] - p[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

TEST(shadows_feelers, SmallOpaqueBoxCastsItsShadow) {
  // A box 1 x 0.5 x 1 at y = 5..5.5: its shadow on the ground is where the segment from the
  // point to the light meets it (decided with the box grown and shrunk by 0.01, so pixels on
  // the shadow's edge are left out).
  const Color ambient{0.3, 0.2, 0.1};
  const Vec3 lo{-0.5, 5.0, -0.5}, hi{0.5, 5.5, 0.5};
  for (TransparencyModel model : {TransparencyModel::simple, TransparencyModel::refraction}) {
    const Scene scene = shadow_scene(ambient, test::box_json("wall", lo, hi)).build();
    const Image image = test::render(scene, options(model));
    int shadowed = 0, lit = 0, wrong = 0;
    const Vec3 m{0.01};
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const Vec3 p = test::ground_point(scene, x, y);
        const bool surely_in = segment_hits_box(p, kLight, lo + m, hi - m);
        const bool maybe_in = segment_hits_box(p, kLight, lo - m, hi + m);
        if (surely_in != maybe_in) continue;
        const Color want = surely_in ? kKa * ambient * kGround : unshadowed(p, ambient);
        (surely_in ? shadowed : lit)++;
        if (!test::near_rel(image.at(x, y), want, 1e-6) && ++wrong <= 3)
          ADD_FAILURE() << "pixel " << x << ", " << y << (surely_in ? " (shadow)" : " (lit)")
                        << ": " << test::str(image.at(x, y)) << " vs " << test::str(want);
      }
    EXPECT_EQ(wrong, 0);
    // The shadow is the box seen from the light, scaled by 10 / (10 - 5.5 .. 5): ~2 x 2 units.
    EXPECT_GT(shadowed, 500);
    EXPECT_GT(lit, 300);
  }
}

TEST(shadows_feelers, NoShadowsOptionEqualsStageShading) {
  // options.shadows = false at stage shadows sends no feelers: the picture of stage shading,
  // bit for bit, however much the feelers would have darkened it.
  const Scene scene =
      shadow_scene(Color(0.3),
                   kBox + ", " + test::box_json("wall", {-0.5, 5.0, -0.5}, {0.5, 5.5, 0.5}))
          .build();
  for (TransparencyModel model : {TransparencyModel::simple, TransparencyModel::refraction}) {
    const Image off = test::render(scene, options(model, Stage::shadows, false));
    const Image shading = test::render(scene, options(model, Stage::shading));
    const Image on = test::render(scene, options(model));
    EXPECT_EQ(off.data(), shading.data());
    EXPECT_NE(on.data(), shading.data());
  }
}

}  // namespace
}  // namespace raystep
