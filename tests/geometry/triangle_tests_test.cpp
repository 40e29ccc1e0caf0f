// The three ray-triangle tests must answer the same question. The world-space test of lesson 1
// (Moller-Trumbore) is the independent reference for the frame test of lesson 2 (SPEC 3) and
// for its sheared twin, the watertight test: on random rays and triangles they must agree on
// hit or miss everywhere except within rounding distance of an edge (where the tie rules differ
// on purpose), and agree on t, u and v where both hit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/frame.hpp"
#include "geometry/triangle_frame.hpp"
#include "geometry/triangle_watertight.hpp"
#include "geometry/triangle_world.hpp"

namespace raystep {
namespace {

constexpr int kCases = 100'000;
constexpr double kEdgeBand = 1e-9;  // a disagreement closer than this to an edge is rounding
constexpr double kAgree = 1e-9;     // t, u, v of two tests that both hit

struct Case {
  Ray ray;
  Vec3 a, b, c;
};

// Random triangles in the unit cube, rays from 3 to 6 units away aimed at a point of the
// triangle's plane with barycentrics in [-0.25, 1.25]: about half hit, and many pass near an
// edge or a vertex.
std::vector<Case> make_cases() {
  std::mt19937_64 rng(123456789);
  std::uniform_real_distribution<double> cube(-1.0, 1.0), weight(-0.25, 1.25), far(3.0, 6.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Case> cases;
  cases.reserve(kCases);
  while (cases.size() < kCases) {
    Case k;
    k.a = {cube(rng), cube(rng), cube(rng)};
    k.b = {cube(rng), cube(rng), cube(rng)};
    k.c = {cube(rng), cube(rng), cube(rng)};
    Vec3 away{gauss(rng), gauss(rng), gauss(rng)};
    if (glm::length(away) < 1e-6) continue;
    k.ray.origin = far(rng) * glm::normalize(away);
    const double u = weight(rng), v = weight(rng);
    const Vec3 target = (1 - u - v) * k.a + u * k.b + v * k.c;
    k.ray.direction = glm::normalize(target - k.ray.origin);
    cases.push_back(k);
  }
  return cases;
}

// An independent measure, in long double, of how far from the triangle's boundary the ray
// meets its plane: the distance from that point to the nearest of the three edges (segments).
// Infinity when the ray is parallel to the plane.
using LVec = std::array<long double, 3>;
LVec lv(const Vec3& v) { return {v.x, v.y, v.z}; }
LVec sub(const LVec& p, const LVec& q) { return {p[0] - q[0], p[1] - q[1], p[2] - q[2]}; }
long double dot(const LVec& p, const LVec& q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; }
LVec cross(const LVec& p, const LVec& q) {
  return {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
}

long double segment_distance(const LVec& p, const LVec& a, const LVec& b) {
  const LVec ab = sub(b, a), ap = sub(p, a);
  long double s = dot(ap, ab) / dot(ab, ab);
  s = std::clamp<long double>(s, 0.0L, 1.0L);
  const LVec q{a[0] + s * ab[0] - p[0], a[1] + s * ab[1] - p[1], a[2] + s * ab[2] - p[2]};
  return std::sqrt(dot(q, q));
}

long double distance_to_edges(const Case& k) {
  const LVec o = lv(k.ray.origin), d = lv(k.ray.direction), a = lv(k.a), b = lv(k.b), c = lv(k.c);
  const LVec n = cross(sub(b, a), sub(c, a));
  const long double denom = dot(n, d);
  if (denom == 0.0L) return INFINITY;
  const long double t = dot(n, sub(a, o)) / denom;
  const LVec p{o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
  return std::min(
      {segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
}

using Test = std::function<std::optional<TriangleHit>(const Case&)>;

// Runs `candidate` against the world-space reference on every case and checks the contract.
void compare_with_world(const Test& candidate, const char* name) {
  const auto cases = make_cases();
  int hits = 0, misses = 0, near_edge_disagreements = 0, disagreements = 0, value_mismatches = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& k = cases[i];
    const auto ref = intersect_triangle_world(k.ray, k.a, k.b, k.c);
    const auto got = candidate(k);
    (ref ? hits : misses)++;
    if (ref.has_value() != got.has_value()) {
      if (distance_to_edges(k) < kEdgeBand) {
        ++near_edge_disagreements;
      } else if (++disagreements <= 5) {
        ADD_FAILURE() << name << " case " << i << ": world says " << (ref ? "hit" : "miss") << ", "
                      << name << " says " << (got ? "hit" : "miss")
                      << ", distance to the nearest edge " << double(distance_to_edges(k));
      }
      continue;
    }
    if (ref && got) {
      const bool same = std::abs(ref->t - got->t) <= kAgree &&
                        std::abs(ref->u - got->u) <= kAgree && std::abs(ref->v - got->v) <= kAgree;
      if (!same && ++value_mismatches <= 5) {
        ADD_FAILURE() << name << " case " << i << ": world (t, u, v) = (" << ref->t << ", "
                      << ref->u << ", " << ref->v << "), " << name << " = (" << got->t << ", "
                      << got->u << ", " << got->v << ")";
      }
    }
  }
  std::cout << "[ info ] " << name << " vs world on " << cases.size() << " cases: " << hits
            << " hits, " << misses << " misses, " << near_edge_disagreements
            << " disagreements within " << kEdgeBand << " of an edge\n";
  // The comparison is only meaningful when both answers are common.
  EXPECT_GT(hits, kCases / 5);
  EXPECT_GT(misses, kCases / 5);
  EXPECT_EQ(disagreements, 0) << "hit/miss disagreements away from the edges";
  EXPECT_EQ(value_mismatches, 0) << "hits whose t, u or v differ by more than " << kAgree;
}

TEST(TriangleTests, FrameAgreesWithWorld) {
  compare_with_world(
      [](const Case& k) {
        return intersect_triangle_frame(Frame::from_ray(k.ray.origin, k.ray.direction), k.a, k.b,
                                        k.c);
      },
      "frame");
}

TEST(TriangleTests, WatertightAgreesWithWorld) {
  compare_with_world(
      [](const Case& k) { return intersect_triangle_watertight(ShearedRay(k.ray), k.a, k.b, k.c); },
      "watertight");
}

// A few known answers, so that a test which agrees with a wrong reference still fails: the
// triangle (0,0,0) (1,0,0) (0,1,0) seen from z = 2 looking down.
TEST(TriangleTests, KnownAnswers) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const Ray down{{0.25, 0.5, 2.0}, {0, 0, -1}};
  for (int which = 0; which < 3; ++which) {
    std::optional<TriangleHit> h;
    if (which == 0) h = intersect_triangle_world(down, a, b, c);
    if (which == 1)
      h = intersect_triangle_frame(Frame::from_ray(down.origin, down.direction), a, b, c);
    if (which == 2) h = intersect_triangle_watertight(ShearedRay(down), a, b, c);
    ASSERT_TRUE(h) << "test " << which;
    EXPECT_NEAR(h->t, 2.0, 1e-12) << "test " << which;
    EXPECT_NEAR(h->u, 0.25, 1e-12) << "test " << which;  // weight of B = x
    EXPECT_NEAR(h->v, 0.5, 1e-12) << "test " << which;   // weight of C = y
  }
  // Behind the origin: a miss for all three (t must be > 0).
  const Ray up{{0.25, 0.25, 2.0}, {0, 0, 1}};
  EXPECT_FALSE(intersect_triangle_world(up, a, b, c));
  EXPECT_FALSE(intersect_triangle_frame(Frame::from_ray(up.origin, up.direction), a, b, c));
  EXPECT_FALSE(intersect_triangle_watertight(ShearedRay(up), a, b, c));
  // Outside the triangle (x + y > 1): a miss.
  const Ray beside{{0.75, 0.75, 2.0}, {0, 0, -1}};
  EXPECT_FALSE(intersect_triangle_world(beside, a, b, c));
  EXPECT_FALSE(intersect_triangle_frame(Frame::from_ray(beside.origin, beside.direction), a, b, c));
  EXPECT_FALSE(intersect_triangle_watertight(ShearedRay(beside), a, b, c));
}

}  // namespace
}  // namespace raystep
