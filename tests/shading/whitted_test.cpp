// SPEC 5, the Whitted model on a scene that can be computed by hand (analytic_scene.hpp): a
// flat plane at y = 0 facing +Y, a camera looking straight down, one omni light. Every pixel
// shows a known world point P, so
//   I = Ka Ia C + Kd C I_light cos(theta) + Ks I_light cos^p(alpha),
// theta the angle between +Y and the direction from P to the light, alpha the angle between
// that direction and the mirror direction of the view ray. Lights have no distance fall-off.
#include "shading/whitted.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "shading/analytic_scene.hpp"

namespace raystep {
namespace {

using test::PlaneScene;

RenderOptions at(Stage s) {
  RenderOptions o;
  o.stage = s;
  o.threads = 2;
  return o;
}

double cos_theta(const Vec3& p, const Vec3& light) { return glm::normalize(light - p).y; }

// The light sits well above the plane. (Were the light direction taken from the feeler's
// origin, lifted Tracer::kOffsetScale (1 + |P|) off the surface, instead of from the surface
// point, cos(theta) would be off by about kOffsetScale (1 + |P|) sin^2(theta) / height.)
const Vec3 kLight{3.0, 20.0, 2.0};
const Color kIntensity{0.9, 0.6, 0.3};

TEST(shading_whitted, DiffuseIsKdTimesIntensityTimesCosine) {
  PlaneScene ps;
  ps.lights = test::omni_json(kLight, kIntensity);
  const Scene scene = ps.build();
  for (Stage stage : {Stage::shading, Stage::shadows}) {
    for (TransparencyModel model : {TransparencyModel::refraction, TransparencyModel::simple}) {
      SCOPED_TRACE(testing::Message() << stage_name(stage) << " model " << int(model));
      RenderOptions o = at(stage);
      o.transparency = model;
      const Image image = test::render(scene, o);
      // White surface: C = 1, Ka = Ks = 0, no ambient light.
      const int off = test::count_pixels_off(scene, image, [&](int, int, const Vec3& p) {
        return 0.8 * kIntensity * cos_theta(p, kLight);
      });
      EXPECT_EQ(off, 0);
    }
  }
  // Not a constant image: the cosine varies across the view, highest under the light (3, 2)
  // and lower at the far corner (-4.9, 3.7) than at the near one (4.9, -3.7).
  const Image image = test::render(scene, at(Stage::shading));
  EXPECT_GT(image.at(63, 0).r - image.at(0, 47).r, 0.01);
}

TEST(shading_whitted, DiffuseAtSteepLight) {
  // A low light: cos(theta) runs from ~0.2 to ~0.6 over the view, a strong check of Lambert.
  // Lighting must be computed at the surface point itself: the offset that lifts a feeler's
  // origin off the surface must not move the point that is lit.
  const Vec3 light{-12.0, 4.0, 1.0};
  PlaneScene ps;
  ps.lights = test::omni_json(light, kIntensity);
  const Scene scene = ps.build();
  const Image image = test::render(scene, at(Stage::shadows));
  EXPECT_EQ(
      test::count_pixels_off(
          scene, image,
          [&](int, int, const Vec3& p) { return 0.8 * kIntensity * cos_theta(p, light); }, 1e-6),
      0);
}

TEST(shading_whitted, AmbientAddsKaIaC) {
  PlaneScene ps;
  ps.ground.color = {1.0, 0.5, 0.25};
  ps.ground.ka = 0.2;
  ps.ground.kd = 0.8;  // ka + kd = 1: Part = 0
  ps.ambient = {0.3, 0.2, 0.1};
  ps.lights = test::omni_json(kLight, kIntensity);
  const Scene scene = ps.build();
  const Color c = ps.ground.color;
  for (Stage stage : {Stage::shading, Stage::shadows}) {
    SCOPED_TRACE(stage_name(stage));
    const Image image = test::render(scene, at(stage));
    EXPECT_EQ(test::count_pixels_off(scene, image,
                                     [&](int, int, const Vec3& p) {
                                       return 0.2 * ps.ambient * c +
                                              0.8 * c * kIntensity * cos_theta(p, kLight);
                                     }),
              0);
  }
  // With no lights at all, only the ambient term: exactly Ka Ia C everywhere.
  PlaneScene dark = ps;
  dark.lights = "";
  const Scene unlit = dark.build();
  const Image image = test::render(unlit, at(Stage::shadows));
  EXPECT_EQ(test::count_pixels_off(unlit, image,
                                   [&](int, int, const Vec3&) { return 0.2 * ps.ambient * c; }),
            0);
}

TEST(shading_whitted, SpecularHighlightAtTheMirrorPoint) {
  // The camera is at (0, 10, 0). Pixel (40, 30) shows the ground point P (found from its
  // primary ray). A light at the camera's height 10, above the point 2P, is seen mirrored in
  // P: P lies half way between the camera's and the light's feet, so the view ray's mirror
  // direction at P points exactly at the light (cos alpha = 1).
  PlaneScene ps;
  ps.ground.kd = 0.5;
  ps.ground.ks = 0.3;
  ps.ground.phong = 50;
  const Camera cam = PlaneScene{}.build().camera;  // the same camera, to find P
  const int mx = 40, my = 30;
  const Ray r = cam.ray_through(mx + 0.5, my + 0.5);
  const Vec3 p = r.origin - r.origin.y / r.direction.y * r.direction;
  const Vec3 light{2.0 * p.x, 10.0, 2.0 * p.z};
  ps.lights = test::omni_json(light, kIntensity);
  const Scene scene = ps.build();
  for (Stage stage : {Stage::shading, Stage::shadows}) {
    SCOPED_TRACE(stage_name(stage));
    const Image image = test::render(scene, at(stage));
    // At the mirror point cos(alpha) = 1: Ks I + Kd C I cos(theta).
    const Color want = 0.3 * kIntensity + 0.5 * kIntensity * cos_theta(p, light);
    EXPECT_TRUE(test::near_rel(image.at(mx, my), want, 1e-6))
        << test::str(image.at(mx, my)) << " vs " << test::str(want);
    // Every pixel: the full Phong term, with the mirror direction of its own view ray.
    const int off = test::count_pixels_off(
        scene, image,
        [&](int x, int y, const Vec3& q) {
          const Vec3 d = scene.camera.ray_through(x + 0.5, y + 0.5).direction;
          const Vec3 mirror{d.x, -d.y, d.z};
          const Vec3 l = glm::normalize(light - q);
          const double ca = std::max(0.0, glm::dot(mirror, l));
          return 0.3 * kIntensity * std::pow(ca, 50.0) + 0.5 * kIntensity * l.y;
        },
        1e-6);
    EXPECT_EQ(off, 0);
    // The highlight is the brightest pixel of the image.
    double brightest = 0.0;
    int bx = -1, by = -1;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        if (image.at(x, y).r > brightest) brightest = image.at(x, y).r, bx = x, by = y;
    EXPECT_EQ(bx, mx);
    EXPECT_EQ(by, my);
  }
}

TEST(shading_whitted, LightTermsFormula) {
  // light_terms() directly: diffuse Kd C I (N.L), specular Ks I cos^p (light-coloured), and
  // nothing from a light behind the surface.
  Material m;
  m.kd = 0.6;
  m.ks = 0.25;
  m.phong = 8;
  const Color c{0.5, 1.0, 0.2}, in{1.0, 0.5, 0.25};
  const Vec3 n{0.0, 0.0, 1.0};
  const Vec3 l = glm::normalize(Vec3(1.0, 0.0, 1.0));
  const Vec3 mirror = glm::normalize(Vec3(0.0, 1.0, 1.0));
  const LightTerms t = light_terms(m, c, n, mirror, l, in);
  EXPECT_NEAR(t.n_dot_l, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(t.cos_alpha, 0.5, 1e-15);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(t.diffuse[k], 0.6 * c[k] * in[k] * std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(t.specular[k], 0.25 * in[k] * std::pow(0.5, 8), 1e-15);
  }
  const LightTerms behind = light_terms(m, c, n, mirror, -l, in);
  EXPECT_EQ(behind.diffuse, Color(0.0));
  EXPECT_EQ(behind.specular, Color(0.0));
  EXPECT_EQ(ambient_term(m, c, Color(0.5)), m.ka * 0.5 * c);
}

}  // namespace
}  // namespace raystep
