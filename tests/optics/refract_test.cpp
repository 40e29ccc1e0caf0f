// SPEC 4, refraction by Snell's law n1 sin a1 = n2 sin a2, T = eta I + (eta cos1 - cos2) N,
// and total internal reflection beyond the critical angle asin(n2 / n1).
#include "optics/refract.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/random.hpp"

namespace raystep {
namespace {

using test::random_unit;

double sin_between(const Vec3& a, const Vec3& b) { return glm::length(glm::cross(a, b)); }

// A unit incident direction at angle a to the normal (0, 0, 1), travelling down (-Z) in the
// XZ plane: the normal faces the incident side.
Vec3 incident_at(double a) { return {std::sin(a), 0.0, -std::cos(a)}; }

TEST(optics_refract, SnellsLawOnRandomInputs) {
  std::mt19937_64 rng(1234);
  std::uniform_real_distribution<double> index(1.0, 2.5);
  int refracted = 0, total = 0;
  for (int k = 0; k < 10000; ++k) {
    const Vec3 i = random_unit(rng);
    Vec3 n = random_unit(rng);
    if (glm::dot(n, i) > 0.0) n = -n;  // refract() wants the normal on the incident side
    const double n1 = index(rng), n2 = index(rng);
    const double sin1 = sin_between(i, n);
    const auto t = refract(i, n, n1, n2);
    if (!t) {
      // No refracted ray only when Snell's law has no solution: n1 sin a1 > n2.
      ASSERT_GT(n1 * sin1, n2 * (1.0 - 1e-12)) << k;
      ++total;
      continue;
    }
    ++refracted;
    ASSERT_LE(n1 * sin1, n2 * (1.0 + 1e-12)) << k;
    const Vec3 d = t->direction;
    // T is unit length.
    ASSERT_NEAR(glm::length(d), 1.0, 1e-12) << k;
    // Snell: n1 sin a1 = n2 sin a2, the sines measured from the normal.
    ASSERT_NEAR(n1 * sin1, n2 * sin_between(d, n), 1e-12) << k;
    // T leaves on the far side of the surface.
    ASSERT_LE(glm::dot(d, n), 1e-12) << k;
    // The cosines it reports are those of I and T against the normal.
    ASSERT_NEAR(t->cos_incident, -glm::dot(i, n), 1e-12) << k;
    ASSERT_NEAR(t->cos_transmitted, -glm::dot(d, n), 1e-12) << k;
    // Coplanar with I and N, and bent on the same side (the tangential parts point the same
    // way).
    const Vec3 plane = glm::cross(i, n);
    if (glm::length(plane) > 1e-6) {
      ASSERT_NEAR(glm::dot(d, plane / glm::length(plane)), 0.0, 1e-12) << k;
      const Vec3 it = i - glm::dot(i, n) * n, dt = d - glm::dot(d, n) * n;
      ASSERT_GE(glm::dot(it, dt), 0.0) << k;
    }
  }
  // Both outcomes occurred (indices drawn in both orders).
  EXPECT_GT(refracted, 5000);
  EXPECT_GT(total, 100);
}

TEST(optics_refract, KnownAngles) {
  // Normal incidence goes straight through.
  const auto straight = refract({0.0, 0.0, -1.0}, {0.0, 0.0, 1.0}, 1.0, 1.5);
  ASSERT_TRUE(straight);
  EXPECT_NEAR(straight->direction.x, 0.0, 1e-15);
  EXPECT_NEAR(straight->direction.z, -1.0, 1e-15);
  // Air to glass at 30 degrees: sin a2 = 0.5 / 1.5 = 1/3, bent towards the normal.
  const auto t = refract(incident_at(M_PI / 6), {0.0, 0.0, 1.0}, 1.0, 1.5);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->direction.x, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(t->direction.z, -std::sqrt(8.0) / 3.0, 1e-15);
  // Equal indices: no bending at any angle.
  const Vec3 i = incident_at(1.2);
  const auto same = refract(i, {0.0, 0.0, 1.0}, 1.33, 1.33);
  ASSERT_TRUE(same);
  EXPECT_NEAR(glm::length(same->direction - i), 0.0, 1e-15);
}

TEST(optics_refract, CriticalAngle) {
  // Glass to air: asin(1 / 1.5) (41.81 degrees); none from the less dense side or at equal
  // indices.
  const auto c = critical_angle(1.5, 1.0);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(*c, std::asin(1.0 / 1.5));
  EXPECT_NEAR(*c * 180.0 / M_PI, 41.8103149, 1e-6);
  EXPECT_FALSE(critical_angle(1.0, 1.5));
  EXPECT_FALSE(critical_angle(1.5, 1.5));
}

TEST(optics_refract, TotalInternalReflectionExactlyBeyondTheCriticalAngle) {
  const Vec3 n{0.0, 0.0, 1.0};
  for (const auto& [n1, n2] : {std::pair{1.5, 1.0}, std::pair{2.4, 1.33}, std::pair{1.33, 1.0}}) {
    SCOPED_TRACE(testing::Message() << n1 << " -> " << n2);
    const double c = *critical_angle(n1, n2);
    // Just above: no refracted ray.
    EXPECT_FALSE(refract(incident_at(c + 1e-9), n, n1, n2));
    EXPECT_FALSE(refract(incident_at(c + 1e-3), n, n1, n2));
    EXPECT_FALSE(refract(incident_at(M_PI / 2 - 1e-6), n, n1, n2));
    // Just below: a refracted ray, leaving almost along the surface (a2 close to 90 degrees).
    const auto t = refract(incident_at(c - 1e-9), n, n1, n2);
    ASSERT_TRUE(t);
    EXPECT_NEAR(glm::length(t->direction), 1.0, 1e-12);
    EXPECT_LT(t->cos_transmitted, 1e-3);
    EXPECT_GT(std::abs(t->direction.x), 1.0 - 1e-6);
    EXPECT_TRUE(refract(incident_at(c - 1e-3), n, n1, n2));
  }
}

}  // namespace
}  // namespace raystep
