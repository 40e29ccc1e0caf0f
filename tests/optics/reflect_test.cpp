// SPEC 4, the law of reflection R = I - 2 (N.I) N, checked on random inputs: the angle of
// reflection equals the angle of incidence, R lies in the plane of I and N, |R| = 1 and the
// tangential part of I is kept. And the ray-frame form of the original, reflect_in_frame(N),
// is the same formula with I = (0, 0, 1).
#include "optics/reflect.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/random.hpp"

namespace raystep {
namespace {

using test::random_unit;

// The angle between two unit vectors, accurate at every angle (acos is not near 0 and pi).
double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

TEST(optics_reflect, LawOfReflectionOnRandomDirections) {
  std::mt19937_64 rng(20240601);
  int checked = 0;
  for (int k = 0; k < 10000; ++k) {
    const Vec3 i = random_unit(rng), n = random_unit(rng);
    const Vec3 r = reflect(i, n);
    // |R| = 1: reflection is an isometry.
    ASSERT_NEAR(glm::length(r), 1.0, 1e-12) << k;
    // Angle in = angle out, measured from the normal: the angle between -I and N equals the
    // angle between R and N (the normal component is reversed). Works for either
    // orientation of N.
    ASSERT_NEAR(angle_between(-i, n), angle_between(r, n), 1e-12) << k;
    ASSERT_NEAR(glm::dot(r, n), -glm::dot(i, n), 1e-12) << k;
    // The tangential part is kept: R - (R.N) N = I - (I.N) N.
    const Vec3 rt = r - glm::dot(r, n) * n, it = i - glm::dot(i, n) * n;
    ASSERT_NEAR(glm::length(rt - it), 0.0, 1e-12) << k;
    // Coplanar: R is perpendicular to I x N (skip I nearly parallel to N, where the plane is
    // undefined).
    const Vec3 plane = glm::cross(i, n);
    if (glm::length(plane) > 1e-6) {
      ASSERT_NEAR(glm::dot(r, plane / glm::length(plane)), 0.0, 1e-12) << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 9900);
}

TEST(optics_reflect, KnownMirrorDirections) {
  // A ray going down at 45 degrees onto a floor leaves going up at 45 degrees.
  const Vec3 i = glm::normalize(Vec3(1.0, -1.0, 0.0));
  const Vec3 r = reflect(i, {0.0, 1.0, 0.0});
  EXPECT_NEAR(r.x, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(r.y, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(r.z, 0.0);
  // Normal incidence: straight back. The normal's orientation does not matter.
  EXPECT_EQ(reflect({0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}), Vec3(0.0, 0.0, -1.0));
  EXPECT_EQ(reflect({0.0, 0.0, 1.0}, {0.0, 0.0, 1.0}), Vec3(0.0, 0.0, -1.0));
  // Grazing (I perpendicular to N): unchanged.
  EXPECT_EQ(reflect({1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}), Vec3(1.0, 0.0, 0.0));
}

TEST(optics_reflect, InFrameEqualsReflectOfPlusZ) {
  // In the ray's own frame the incident direction is +Z, and the original's six-multiplication
  // form (-2 Nx Nz, -2 Ny Nz, 1 - 2 Nz^2) must be the general formula for I = (0, 0, 1).
  std::mt19937_64 rng(7);
  for (int k = 0; k < 10000; ++k) {
    const Vec3 n = random_unit(rng);
    const Vec3 a = reflect_in_frame(n), b = reflect({0.0, 0.0, 1.0}, n);
    ASSERT_NEAR(a.x, b.x, 1e-15) << k;
    ASSERT_NEAR(a.y, b.y, 1e-15) << k;
    ASSERT_NEAR(a.z, b.z, 1e-15) << k;
    ASSERT_NEAR(glm::length(a), 1.0, 1e-12) << k;
  }
}

}  // namespace
}  // namespace raystep
