// SPEC 4, the two transparency models as secondary_rays_in_frame() applies them, in the
// incident ray's frame (I = +Z, the normal n faces the ray: n.z < 0).
//   refraction: Kr + Kt = Part = 1 - Ka - Kd - Ks, split by Fresnel; index above 10000: a
//               metal, Kr = Part only; total internal reflection: Kr = Part only.
//   simple:     Kr, Kt the material's own; the transmitted ray keeps the direction +Z.
#include "optics/transparency.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "optics/fresnel.hpp"
#include "optics/reflect.hpp"
#include "optics/refract.hpp"

namespace raystep {
namespace {

// A unit normal facing a ray along +Z, at angle a from -Z.
Vec3 normal_at(double a, double azimuth = 0.3) {
  return {std::sin(a) * std::cos(azimuth), std::sin(a) * std::sin(azimuth), -std::cos(a)};
}

Material glassy() {
  Material m;
  m.ka = 0.05;
  m.kd = 0.1;
  m.ks = 0.05;  // Part = 0.8
  m.kr = 0.3;   // ignored by the refraction model
  m.kt = 0.6;
  return m;
}

TEST(optics_transparency, RefractionModelSplitsPartByFresnel) {
  const Material m = glassy();
  const double part = 1.0 - m.ka - m.kd - m.ks;
  ASSERT_NEAR(m.part(), 0.8, 1e-15);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(0.0, M_PI / 2 - 1e-3), azimuth(0.0, 2 * M_PI);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 n = normal_at(angle(rng), azimuth(rng));
    const auto s = secondary_rays_in_frame(TransparencyModel::refraction, m, n, 1.0, 1.5);
    // Kr + Kt is all of Part: what the local terms leave goes to the two rays.
    ASSERT_NEAR(s.kr + s.kt, part, 1e-12) << k;
    ASSERT_NEAR(s.part, part, 1e-15);
    ASSERT_FALSE(s.metal);
    ASSERT_FALSE(s.total_internal_reflection);
    ASSERT_TRUE(s.fresnel);
    ASSERT_TRUE(s.transmitted);
    // Kr = Part F, with F from the refracted cosines.
    const auto t = refract({0.0, 0.0, 1.0}, n, 1.0, 1.5);
    ASSERT_TRUE(t);
    const double f = fresnel_unpolarised(1.0, 1.5, t->cos_incident, t->cos_transmitted);
    ASSERT_NEAR(*s.fresnel, f, 1e-15);
    ASSERT_NEAR(s.kr, part * f, 1e-15);
    // The two directions: the mirror one and Snell's one.
    ASSERT_NEAR(glm::length(s.reflected - reflect_in_frame(n)), 0.0, 1e-15);
    ASSERT_NEAR(glm::length(*s.transmitted - t->direction), 0.0, 1e-12);
    ASSERT_NEAR(glm::length(*s.transmitted), 1.0, 1e-12);
  }
  // Normal incidence into glass: F = 0.04, so Kr = 0.032 and Kt = 0.768.
  const auto s =
      secondary_rays_in_frame(TransparencyModel::refraction, m, {0.0, 0.0, -1.0}, 1.0, 1.5);
  EXPECT_NEAR(s.kr, 0.8 * 0.04, 1e-15);
  EXPECT_NEAR(s.kt, 0.8 * 0.96, 1e-15);
}

TEST(optics_transparency, MetalReflectsPartOnly) {
  const Material m = glassy();
  for (double index : {10000.5, 1e5, 1e6}) {
    const auto s =
        secondary_rays_in_frame(TransparencyModel::refraction, m, normal_at(0.4), 1.0, index);
    EXPECT_TRUE(s.metal) << index;
    EXPECT_NEAR(s.kr, 0.8, 1e-15);
    EXPECT_EQ(s.kt, 0.0);
    EXPECT_FALSE(s.transmitted);
    EXPECT_NEAR(glm::length(s.reflected - reflect_in_frame(normal_at(0.4))), 0.0, 1e-15);
  }
  // "Above 10000": an index of exactly 10000 is still a dielectric.
  const auto s =
      secondary_rays_in_frame(TransparencyModel::refraction, m, normal_at(0.4), 1.0, 10000.0);
  EXPECT_FALSE(s.metal);
  EXPECT_TRUE(s.transmitted);
  EXPECT_NEAR(s.kr + s.kt, 0.8, 1e-12);
}

TEST(optics_transparency, TotalInternalReflectionGivesPartToReflection) {
  const Material m = glassy();
  const double c = *critical_angle(1.5, 1.0);
  for (double a : {c + 1e-6, c + 0.1, 1.5}) {
    const auto s =
        secondary_rays_in_frame(TransparencyModel::refraction, m, normal_at(a), 1.5, 1.0);
    EXPECT_TRUE(s.total_internal_reflection) << a;
    EXPECT_FALSE(s.metal);
    EXPECT_NEAR(s.kr, 0.8, 1e-15);
    EXPECT_EQ(s.kt, 0.0);
    EXPECT_FALSE(s.transmitted);
    EXPECT_FALSE(s.fresnel);
  }
  // Just inside the critical angle there is a transmitted ray, and F is close to 1.
  const auto s =
      secondary_rays_in_frame(TransparencyModel::refraction, m, normal_at(c - 1e-6), 1.5, 1.0);
  EXPECT_FALSE(s.total_internal_reflection);
  ASSERT_TRUE(s.fresnel);
  EXPECT_GT(*s.fresnel, 0.9);
  EXPECT_NEAR(s.kr + s.kt, 0.8, 1e-12);
}

TEST(optics_transparency, OpaqueMaterialSendsNoRays) {
  // The defaults 0.1 + 0.7 + 0.2 leave Part = 0 (not 1e-17).
  const Material m;
  EXPECT_EQ(m.part(), 0.0);
  const auto s =
      secondary_rays_in_frame(TransparencyModel::refraction, m, normal_at(0.2), 1.0, 1.5);
  EXPECT_EQ(s.kr, 0.0);
  EXPECT_EQ(s.kt, 0.0);
  EXPECT_FALSE(s.transmitted);
}

TEST(optics_transparency, SimpleModelUsesTheTrianglesOwnCoefficients) {
  const Material m = glassy();
  for (double a : {0.0, 0.5, 1.2}) {
    for (double n2 : {1.5, 1e5}) {  // the index is not used by the simple model
      const Vec3 n = normal_at(a);
      const auto s = secondary_rays_in_frame(TransparencyModel::simple, m, n, 1.0, n2);
      EXPECT_EQ(s.kr, 0.3);
      EXPECT_EQ(s.kt, 0.6);
      ASSERT_TRUE(s.transmitted);
      // Straight on: exactly the incident direction, +Z in the frame.
      EXPECT_EQ(*s.transmitted, Vec3(0.0, 0.0, 1.0));
      EXPECT_NEAR(glm::length(s.reflected - reflect_in_frame(n)), 0.0, 1e-15);
      EXPECT_FALSE(s.metal);
      EXPECT_FALSE(s.total_internal_reflection);
    }
  }
  // No kt, no transmitted ray.
  Material mirror = m;
  mirror.kt = 0.0;
  const auto s =
      secondary_rays_in_frame(TransparencyModel::simple, mirror, normal_at(0.5), 1.0, 1.5);
  EXPECT_EQ(s.kr, 0.3);
  EXPECT_FALSE(s.transmitted);
}

}  // namespace
}  // namespace raystep
