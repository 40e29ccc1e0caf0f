// The local ray frame (SPEC 3, lesson 2). Every later stage trusts these properties: the
// rotation part is orthonormal (so world_origin can use R^T instead of an inverse), frames
// compose (M(i+1) = L(i+1) M(i) is the frame of the new ray), and a frame can be read back.
#include "core/frame.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/triangle_frame.hpp"

namespace raystep {
namespace {

constexpr double kTol = 1e-12;

std::string str(const Vec3& v) {
  std::ostringstream out;
  out.precision(17);
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

// Directions where the alpha/beta construction has special cases: along the Z axis (r = 0,
// alpha undefined), along X and Y (beta = 90 degrees), and almost along Z.
std::vector<Vec3> awkward_directions() {
  std::vector<Vec3> d = {{0, 0, 1},  {0, 0, -1}, {1, 0, 0}, {-1, 0, 0},    {0, 1, 0},
                         {0, -1, 0}, {1, 1, 0},  {0, 0, 7}, {0, 0, -1e-3}, {3, -4, 0}};
  for (double tiny : {1e-8, 1e-20, 1e-100}) {
    d.push_back({tiny, 0, 1});
    d.push_back({0, -tiny, 1});
    d.push_back({tiny, tiny, -1});
    d.push_back({-tiny, 2 * tiny, 1});
  }
  return d;
}

// Components whose squares leave the normal range of doubles: x, y near 1e-160 square to
// denormals (few significant bits), and lengths near 1e160 square to infinity. The header
// promises any non-zero direction, so these must work too.
std::vector<Vec3> extreme_directions() {
  std::vector<Vec3> d;
  for (double tiny : {1e-155, 1e-160, 1e-165, 1e-200, 1e-310}) {
    d.push_back({tiny, 0, 1});
    d.push_back({0, -tiny, 1});
    d.push_back({tiny, tiny, -1});
    d.push_back({-tiny, 2 * tiny, 1});
  }
  for (double huge : {1e155, 1e160, 1e200}) {
    d.push_back({huge, 0, 0});
    d.push_back({huge, -huge, 0.5 * huge});
    d.push_back({0, 0, -huge});
  }
  return d;
}

// Many random directions of varied length, plus the awkward ones.
std::vector<Vec3> test_directions() {
  std::vector<Vec3> d = awkward_directions();
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> scale(-3.0, 3.0);
  while (d.size() < 5000) {
    const Vec3 v{u(rng), u(rng), u(rng)};
    if (glm::length(v) < 1e-3) continue;
    d.push_back(v * std::pow(10.0, scale(rng)));  // lengths from 1e-3 to 1e3 (need not be unit)
  }
  return d;
}

// How many of `directions` give a frame whose rotation is not a proper rotation (R R^T = I,
// det R = +1) sending the direction to +Z; the first few are reported.
int count_bad_rotations(const std::vector<Vec3>& directions) {
  int failures = 0;
  for (const Vec3& d : directions) {
    const Frame f = Frame::from_direction(d);
    double worst = 0.0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        double dot = 0.0;
        for (int k = 0; k < 3; ++k) dot += f.at(i, k) * f.at(j, k);
        worst = std::max(worst, std::abs(dot - (i == j ? 1.0 : 0.0)));
      }
    }
    const Vec3 r0{f.at(0, 0), f.at(0, 1), f.at(0, 2)}, r1{f.at(1, 0), f.at(1, 1), f.at(1, 2)},
        r2{f.at(2, 0), f.at(2, 1), f.at(2, 2)};
    const double det = glm::dot(glm::cross(r0, r1), r2);
    // The direction itself goes to +Z (scaled first so that huge ones stay finite).
    const Vec3 image = f.apply_vector(d / std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}));
    const double off_axis = std::hypot(image.x, image.y) / glm::length(image);
    const bool translation_zero = f.at(0, 3) == 0.0 && f.at(1, 3) == 0.0 && f.at(2, 3) == 0.0;
    // Written so that NaN fails.
    if (!(worst <= kTol && std::abs(det - 1.0) <= kTol && off_axis <= kTol && image.z > 0.0 &&
          translation_zero)) {
      if (++failures <= 10) {
        ADD_FAILURE() << "direction " << d.x << ", " << d.y << ", " << d.z
                      << ": |R R^T - I| = " << worst << ", det = " << det << ", direction goes to "
                      << str(image);
      }
    }
  }
  return failures;
}

Vec3 random_point(std::mt19937_64& rng, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent);
  return {u(rng), u(rng), u(rng)};
}

Vec3 random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v;
  do v = {n(rng), n(rng), n(rng)};
  while (glm::length(v) < 1e-6);
  return glm::normalize(v);
}

TEST(Frame, SendsTheRayToPlusZ) {
  const Vec3 origin{1, 2, 3}, dir = glm::normalize(Vec3{0.3, -0.5, 0.8});
  const Frame f = Frame::from_ray(origin, dir);
  const Vec3 o = f.apply_point(origin);
  const Vec3 d = f.apply_vector(dir);
  EXPECT_NEAR(glm::length(o), 0.0, 1e-12);
  EXPECT_NEAR(d.x, 0.0, 1e-12);
  EXPECT_NEAR(d.y, 0.0, 1e-12);
  EXPECT_NEAR(d.z, 1.0, 1e-12);
}

// The rotation part must be a proper rotation (R R^T = I, det R = +1) for every direction:
// world_origin() computes -R^T t, which is the inverse only if R is orthonormal, and a
// reflection (det -1) would flip the winding of every triangle and so its front face.
TEST(Frame, RotationIsOrthonormalForAllDirections) {
  EXPECT_EQ(count_bad_rotations(test_directions()), 0);
}

// The same for components at the ends of the double range (see extreme_directions).
TEST(Frame, RotationIsOrthonormalForExtremeComponents) {
  EXPECT_EQ(count_bad_rotations(extreme_directions()), 0);
}

// from_ray reads back: world_origin() and world_direction() recover what the frame was made
// from (the tracer reads every ray from its frame this way, never storing it twice), and points
// on the ray map to (0, 0, s).
TEST(Frame, RoundTripsOriginAndDirection) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 origin = random_point(rng, 100.0);
    const Vec3 dir = random_direction(rng);
    const Frame f = Frame::from_ray(origin, dir * 3.5);  // a non-unit direction is allowed
    const Vec3 o = f.world_origin(), d = f.world_direction();
    ASSERT_NEAR(glm::length(o - origin), 0.0, 1e-12 * 100.0) << "origin " << str(origin);
    ASSERT_NEAR(glm::length(d - dir), 0.0, kTol) << "direction " << str(dir);
    for (double s : {0.0, 0.5, 10.0}) {
      const Vec3 p = f.apply_point(origin + s * dir);
      ASSERT_NEAR(p.x, 0.0, 1e-11 * 100.0);
      ASSERT_NEAR(p.y, 0.0, 1e-11 * 100.0);
      ASSERT_NEAR(p.z, s, 1e-11 * 100.0);
    }
  }
}

// The recursion never builds a secondary ray's frame in world space: it builds L(i+1) in the
// current frame and multiplies, M(i+1) = L(i+1) M(i). That must describe the same ray as the
// frame built directly in the world. The roll about the ray axis may differ (any rotation that
// sends the direction to +Z will do), so we compare what the tracer uses: the origin and
// direction read back, each point's distance along the ray (z) and from it (sqrt(x^2 + y^2)),
// and the answer of the triangle test.
TEST(Frame, CompositionEqualsDirectConstruction) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 2000; ++i) {
    const Frame m = Frame::from_ray(random_point(rng, 10.0), random_direction(rng));
    const Vec3 o2 = random_point(rng, 10.0), d2 = random_direction(rng);
    const Frame direct = Frame::from_ray(o2, d2);
    const Frame composed = Frame::from_ray(m.apply_point(o2), m.apply_vector(d2)) * m;

    ASSERT_NEAR(glm::length(composed.world_origin() - o2), 0.0, 1e-11);
    ASSERT_NEAR(glm::length(composed.world_direction() - d2), 0.0, 1e-12);
    for (int k = 0; k < 5; ++k) {
      const Vec3 p = random_point(rng, 10.0);
      const Vec3 a = direct.apply_point(p), b = composed.apply_point(p);
      ASSERT_NEAR(a.z, b.z, 1e-11) << "distance along the ray of " << str(p);
      ASSERT_NEAR(std::hypot(a.x, a.y), std::hypot(b.x, b.y), 1e-11) << "distance from the ray";
    }
    // A triangle around the ray is hit at the same distance with the same barycentrics.
    const Vec3 centre = o2 + 4.0 * d2;
    const Vec3 ta = centre + random_point(rng, 1.0), tb = centre + random_point(rng, 1.0),
               tc = centre + random_point(rng, 1.0);
    const auto h1 = intersect_triangle_frame(direct, ta, tb, tc);
    const auto h2 = intersect_triangle_frame(composed, ta, tb, tc);
    if (h1 && h2) {
      EXPECT_NEAR(h1->t, h2->t, 1e-9);
      EXPECT_NEAR(h1->u, h2->u, 1e-9);
      EXPECT_NEAR(h1->v, h2->v, 1e-9);
    }
  }
}

// Composition itself: (a * b) applies b first, then a, with the implicit fourth row (0 0 0 1).
TEST(Frame, ProductAppliesRightFactorFirst) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 500; ++i) {
    const Frame a = Frame::from_ray(random_point(rng, 5.0), random_direction(rng));
    const Frame b = Frame::from_ray(random_point(rng, 5.0), random_direction(rng));
    const Vec3 p = random_point(rng, 5.0);
    const Vec3 expected = a.apply_point(b.apply_point(p));
    ASSERT_NEAR(glm::length((a * b).apply_point(p) - expected), 0.0, 1e-12 * 50);
    const Vec3 v = random_direction(rng);
    ASSERT_NEAR(glm::length((a * b).apply_vector(v) - a.apply_vector(b.apply_vector(v))), 0.0,
                1e-12 * 10);
  }
  // The identity is neutral.
  const Frame f = Frame::from_ray({1, 2, 3}, {0.2, 0.3, -0.9});
  for (int k = 0; k < 12; ++k) {
    EXPECT_DOUBLE_EQ((Frame() * f).elements()[k], f.elements()[k]);
    EXPECT_DOUBLE_EQ((f * Frame()).elements()[k], f.elements()[k]);
  }
}

// Moving a frame forward along its own Z (how a secondary ray starts at the hit point): the
// member shortcut must equal the product it abbreviates, and the origin moves along the ray.
TEST(Frame, ShiftedZEqualsShiftTimesFrame) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 origin = random_point(rng, 10.0), dir = random_direction(rng);
    const Frame m = Frame::from_ray(origin, dir);
    const double z = std::uniform_real_distribution<double>(-20.0, 20.0)(rng);
    const Frame a = m.shifted_z(z), b = Frame::shift_z(z) * m;
    for (int k = 0; k < 12; ++k) ASSERT_NEAR(a.elements()[k], b.elements()[k], 1e-14) << k;
    ASSERT_NEAR(glm::length(a.world_origin() - (origin + z * dir)), 0.0, 1e-11);
    ASSERT_NEAR(glm::length(a.world_direction() - dir), 0.0, kTol);
  }
  // shift_z alone: the point (0, 0, z) becomes the new origin.
  const Vec3 p = Frame::shift_z(2.5).apply_point({1, 2, 2.5});
  EXPECT_EQ(p, Vec3(1, 2, 0));
}

}  // namespace
}  // namespace raystep
