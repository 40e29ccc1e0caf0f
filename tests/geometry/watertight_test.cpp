// Lesson 2's promise: a closed mesh lets no ray through. A ray aimed exactly at a shared vertex
// or at a point of a shared edge is where rounding decides, so we aim thousands of rays there
// and require the nearest hit to be the aimed-at point itself (not a miss, and not the far
// side of the sphere seen through a crack). The frame test and the watertight test must never
// fail; the world-space test of lesson 1 is not watertight, and we only report its score.
//
// The watertight claim also relies on the shapes: outward winding (so that front and back
// faces, and so media, are right) is checked here for every built-in closed figure.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "accel/brute_force.hpp"
#include "core/frame.hpp"
#include "scene/scene.hpp"
#include "scene/shapes.hpp"

namespace raystep {
namespace {

// A one-object scene holding the mesh as it is, for the brute-force accelerator.
Scene scene_of(const Mesh& mesh) {
  Scene s;
  s.materials.push_back(Material{});
  Object o;
  o.name = "mesh";
  o.triangle_count = static_cast<uint32_t>(mesh.triangles.size());
  s.objects.push_back(o);
  s.vertices = mesh.vertices;
  for (const auto& tri : mesh.triangles) {
    Triangle t;
    t.v = tri;
    s.triangles.push_back(t);
  }
  return s;
}

// Each undirected edge once.
std::vector<std::pair<uint32_t, uint32_t>> edges_of(const Mesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> seen;
  for (const auto& t : mesh.triangles) {
    for (int i = 0; i < 3; ++i) seen[std::minmax(t[i], t[(i + 1) % 3])]++;
  }
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (const auto& [e, count] : seen) out.push_back(e);
  return out;
}

struct Aim {
  Vec3 origin, target;
};

// Targets on the mesh's shared features: every vertex, every edge midpoint and random points
// along every edge (lerp of its two vertex positions, so exactly on the edge up to rounding).
// Each target is approached from outside, from a random point in a 60-degree cone about the
// outward radial direction, and from inside, from near the centre.
std::vector<Aim> aims_at_features(const Mesh& mesh, const Vec3& centre, double radius) {
  std::vector<Vec3> targets;
  for (const auto& v : mesh.vertices) targets.push_back(v.position);
  std::mt19937_64 rng(2718281828);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& [i, j] : edges_of(mesh)) {
    const Vec3 a = mesh.vertices[i].position, b = mesh.vertices[j].position;
    targets.push_back(0.5 * (a + b));
    for (int k = 0; k < 3; ++k) {
      const double s = unit(rng);
      targets.push_back((1 - s) * a + s * b);
    }
  }
  std::normal_distribution<double> gauss(0.0, 1.0);
  auto random_unit = [&] {
    Vec3 v;
    do v = {gauss(rng), gauss(rng), gauss(rng)};
    while (glm::length(v) < 1e-6);
    return glm::normalize(v);
  };
  std::vector<Aim> aims;
  for (const Vec3& p : targets) {
    const Vec3 n = glm::normalize(p - centre);
    Vec3 away;  // within 60 degrees of the outward normal: the ray enters the sphere at p
    do away = glm::normalize(n + 0.9 * random_unit());
    while (glm::dot(away, n) < 0.5);
    aims.push_back({p + (0.5 + 4.0 * unit(rng)) * radius * away, p});
    aims.push_back({centre + 0.1 * radius * random_unit(), p});  // from inside, leaving at p
  }
  return aims;
}

// How many aimed rays do not hit the mesh at the aimed-at point.
int count_leaks(const Scene& scene, const std::vector<Aim>& aims, TriangleTest test) {
  const BruteForce brute(scene, test);
  TraversalCounts counts;
  int leaks = 0;
  for (const Aim& aim : aims) {
    RayQuery q;
    const Vec3 to = aim.target - aim.origin;
    q.ray = {aim.origin, glm::normalize(to)};
    q.frame = Frame::from_ray(q.ray.origin, q.ray.direction);
    const auto hit = brute.nearest(q, counts, nullptr);
    // A ray through a crack either misses or hits the far side; both are leaks.
    if (!hit || std::abs(hit->t - glm::length(to)) > 1e-9 * (1.0 + glm::length(to))) ++leaks;
  }
  return leaks;
}

class Watertight : public ::testing::Test {
 protected:
  // Not the unit sphere at the origin: awkward centre and radius so coordinates are inexact.
  const Vec3 centre{0.3, -0.2, 0.1};
  const double radius = 1.7;
  const Mesh mesh = make_sphere({centre, radius, 3});
  const Scene scene = scene_of(mesh);
  const std::vector<Aim> aims = aims_at_features(mesh, centre, radius);
};

TEST_F(Watertight, SphereHasTheExpectedTopology) {
  // 20 * 4^3 triangles, closed: every edge is shared by exactly two triangles (else the
  // "no cracks" claim would be about an open mesh).
  EXPECT_EQ(mesh.triangles.size(), 1280u);
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) uses[std::minmax(t[i], t[(i + 1) % 3])]++;
  for (const auto& [e, n] : uses) ASSERT_EQ(n, 2) << "edge " << e.first << "-" << e.second;
  EXPECT_EQ(uses.size(), 1920u);
  EXPECT_EQ(mesh.vertices.size(), 642u);  // Euler: V - E + F = 2
}

TEST_F(Watertight, FrameTestLetsNoRayThrough) {
  const int leaks = count_leaks(scene, aims, TriangleTest::frame);
  EXPECT_EQ(leaks, 0) << "of " << aims.size() << " rays aimed at vertices and edges";
}

TEST_F(Watertight, WatertightTestLetsNoRayThrough) {
  const int leaks = count_leaks(scene, aims, TriangleTest::watertight);
  EXPECT_EQ(leaks, 0) << "of " << aims.size() << " rays aimed at vertices and edges";
}

TEST_F(Watertight, WorldTestLeaksAreOnlyReported) {
  // Moller-Trumbore is not watertight; this is the lesson-2 motivation, not a requirement.
  const int leaks = count_leaks(scene, aims, TriangleTest::world);
  std::cout << "[ info ] world (Moller-Trumbore) test: " << leaks << " of " << aims.size()
            << " rays aimed at vertices and edges leaked\n";
  RecordProperty("world_test_leaks", leaks);
  // Sanity only: it does hit almost everything.
  EXPECT_LT(leaks, static_cast<int>(aims.size() / 10));
}

// Outward winding: (B - A) x (C - A) of every triangle points away from the figure's centre
// (all three figures are convex), and the stored shading normals lie on the same side.
void expect_outward(const Mesh& m, const Vec3& inside, const char* name) {
  int inward = 0, normals_disagree = 0;
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]].position, b = m.vertices[t[1]].position,
               c = m.vertices[t[2]].position;
    const Vec3 n = glm::cross(b - a, c - a);
    const Vec3 centroid = (a + b + c) / 3.0;
    if (!(glm::dot(n, centroid - inside) > 0.0)) ++inward;
    for (int i = 0; i < 3; ++i) {
      if (!(glm::dot(n, m.vertices[t[i]].normal) > 0.0)) ++normals_disagree;
    }
  }
  EXPECT_GT(m.triangles.size(), 0u) << name;
  EXPECT_EQ(inward, 0) << name << ": triangles wound inward";
  EXPECT_EQ(normals_disagree, 0) << name << ": vertex normals on the other side of their face";
}

TEST(ShapeWinding, SphereFacesPointOutward) {
  for (int sub : {0, 1, 3}) {
    const SphereShape s{{1, 2, -3}, 0.75, sub};
    expect_outward(make_sphere(s), s.center, "sphere");
  }
}

TEST(ShapeWinding, BoxFacesPointOutward) {
  const BoxShape b{{-1, 0, 2}, {0.5, 3, 2.25}};
  const Mesh m = make_box(b);
  EXPECT_EQ(m.triangles.size(), 12u);
  expect_outward(m, 0.5 * (b.min + b.max), "box");
}

TEST(ShapeWinding, CylinderFacesPointOutward) {
  CylinderShape c;
  c.base = {0.5, -1, 0.25};
  c.radius = 0.4;
  c.height = 2.0;
  c.segments = 17;
  c.caps = true;
  const Mesh m = make_cylinder(c);
  EXPECT_EQ(m.triangles.size(), 4u * 17u);  // two per side segment, one per segment per cap
  expect_outward(m, c.base + Vec3(0, c.height / 2, 0), "cylinder");
}

TEST(ShapeWinding, PlaneFacesUp) {
  PlaneShape p;
  p.center = {0, 1.5, 0};
  p.size = 4;
  p.divisions = 3;
  const Mesh m = make_plane(p);
  EXPECT_EQ(m.triangles.size(), 2u * 3u * 3u);
  expect_outward(m, p.center - Vec3(0, 1, 0), "plane");  // "inside" is below it
}

}  // namespace
}  // namespace raystep
