// SPEC 4, the unpolarised Fresnel reflectance. The engine computes the cosine (s/p amplitude)
// form; SPEC writes the angle form. Known answers: ((n1 - n2) / (n1 + n2))^2 at normal
// incidence, 1 at grazing incidence, 0 between equal indices, and the two forms agree.
#include "optics/fresnel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "optics/refract.hpp"

namespace raystep {
namespace {

// cos2 for the angle of incidence whose cosine is cos1, by Snell's law (no TIR assumed).
double cos_transmitted(double n1, double n2, double cos1) {
  const double sin2 = n1 / n2 * std::sqrt(1.0 - cos1 * cos1);
  return std::sqrt(1.0 - sin2 * sin2);
}

TEST(optics_fresnel, NormalIncidence) {
  for (const auto& [n1, n2] : {std::pair{1.0, 1.5}, std::pair{1.5, 1.0}, std::pair{1.0, 1.33},
                               std::pair{1.33, 2.4}, std::pair{1.0, 4.0}}) {
    const double want = std::pow((n1 - n2) / (n1 + n2), 2);
    EXPECT_NEAR(fresnel_unpolarised(n1, n2, 1.0, 1.0), want, 1e-15) << n1 << " " << n2;
    // The same through refract() at normal incidence.
    const auto t = refract({0.0, 0.0, -1.0}, {0.0, 0.0, 1.0}, n1, n2);
    ASSERT_TRUE(t);
    EXPECT_NEAR(fresnel_unpolarised(n1, n2, t->cos_incident, t->cos_transmitted), want, 1e-15);
  }
  // Glass in air reflects 4% at normal incidence.
  EXPECT_NEAR(fresnel_unpolarised(1.0, 1.5, 1.0, 1.0), 0.04, 1e-15);
}

TEST(optics_fresnel, TendsToOneAtGrazingIncidence) {
  for (const auto& [n1, n2] : {std::pair{1.0, 1.5}, std::pair{1.0, 1.33}, std::pair{1.2, 2.4}}) {
    SCOPED_TRACE(testing::Message() << n1 << " -> " << n2);
    double previous = fresnel_unpolarised(n1, n2, 1.0, 1.0);
    // From Brewster's angle on, F grows monotonically to 1 as cos1 -> 0.
    for (double cos1 : {0.3, 0.1, 1e-2, 1e-3, 1e-4, 1e-6}) {
      const double f = fresnel_unpolarised(n1, n2, cos1, cos_transmitted(n1, n2, cos1));
      if (cos1 <= 0.1) {
        EXPECT_GT(f, previous) << cos1;
      }
      previous = f;
    }
    // At cos1 = 1e-6 it is within a few 1e-6 of 1: F = 1 - O(cos1).
    EXPECT_NEAR(previous, 1.0, 1e-5);
    EXPECT_DOUBLE_EQ(fresnel_unpolarised(n1, n2, 0.0, cos_transmitted(n1, n2, 0.0)), 1.0);
  }
}

TEST(optics_fresnel, ZeroBetweenEqualIndices) {
  // No boundary, no reflection: what lets a pane of index 1 pass Part per surface (shadows).
  for (double cos1 : {1.0, 0.7, 0.2, 0.01})
    EXPECT_EQ(fresnel_unpolarised(1.0, 1.0, cos1, cos1), 0.0);
}

TEST(optics_fresnel, CosineFormEqualsAngleForm) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> index(1.0, 2.5), angle(1e-3, M_PI / 2 - 1e-3);
  int compared = 0;
  for (int k = 0; k < 10000; ++k) {
    const double n1 = index(rng), n2 = index(rng), a1 = angle(rng);
    const double s2 = n1 / n2 * std::sin(a1);
    if (s2 >= 1.0 || std::abs(n1 - n2) < 1e-6)
      continue;  // TIR, or no boundary (0/0 in the angle form)
    const double a2 = std::asin(s2);
    const double f = fresnel_unpolarised(n1, n2, std::cos(a1), std::cos(a2));
    ASSERT_NEAR(f, fresnel_unpolarised_angles(a1, a2), 1e-12) << n1 << " " << n2 << " " << a1;
    ++compared;
  }
  EXPECT_GT(compared, 6000);
}

TEST(optics_fresnel, WithinZeroAndOne) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> index(1.0, 3.0), cosine(0.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    const double n1 = index(rng), n2 = index(rng), cos1 = cosine(rng);
    const double sin2 = n1 / n2 * std::sqrt(1.0 - cos1 * cos1);
    if (sin2 > 1.0) continue;
    const double f = fresnel_unpolarised(n1, n2, cos1, std::sqrt(1.0 - sin2 * sin2));
    ASSERT_GE(f, 0.0);
    ASSERT_LE(f, 1.0 + 1e-15);
  }
}

}  // namespace
}  // namespace raystep
