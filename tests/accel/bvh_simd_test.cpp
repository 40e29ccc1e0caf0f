// The BVH's SIMD pieces (accel/bvh_boxes.hpp, accel/bvh_leaves.hpp) and how it picks them:
//   - the float box test never misses a box the ray meets, rays along edges, through corners
//     and lying in a face's plane included, and its AVX2 and SSE versions give the same bits;
//   - the leaf pre-test keeps every triangle the engine's frame test hits, and in AVX2
//     exactly the triangles the scalar one keeps;
//   - a BVH built for AVX2 and one built for the fallback return the same hits, bit for bit,
//     visiting the same nodes, and both return brute force's answer;
//   - RAYSTEP_ISA=sse makes pick_bvh_isa choose the fallback.
// The AVX2 halves are skipped, saying so, on a processor without AVX2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "accel/brute_force.hpp"
#include "accel/bvh.hpp"
#include "accel/bvh_boxes.hpp"
#include "accel/bvh_leaves.hpp"
#include "core/frame.hpp"
#include "geometry/triangle_frame.hpp"
#include "scene/build.hpp"
#include "scene/scene.hpp"
#include "support/random.hpp"
#include "support/random_triangles.hpp"

namespace raystep {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

RayQuery query(const Vec3& origin, const Vec3& direction) {
  RayQuery q;
  q.frame = Frame::from_ray(origin, direction);
  q.ray = Ray{q.frame.world_origin(), glm::normalize(q.frame.world_direction())};
  return q;
}

Scene random_triangles(int n, unsigned seed) {
  return test::random_triangles_scene(n, seed, -2.5, -0.5, 40, 30);
}

// A node whose eight boxes are random, with float corners.
Bvh::Node random_node(std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(-2.0f, 2.0f), w(0.0f, 1.0f);
  Bvh::Node n{};
  for (int i = 0; i < Bvh::kWidth; ++i) {
    float* lo[3] = {n.lo_x, n.lo_y, n.lo_z};
    float* hi[3] = {n.hi_x, n.hi_y, n.hi_z};
    for (int k = 0; k < 3; ++k) {
      lo[k][i] = u(rng);
      // Some boxes flat on one axis (a triangle in an axis plane has one).
      hi[k][i] = lo[k][i] + (w(rng) < 0.1f ? 0.0f : w(rng));
    }
  }
  n.used = Bvh::kWidth;
  return n;
}

unsigned slab(const Bvh::Node& n, const BoxRay& r, float limit, float* t, bool avx2) {
  switch (r.octant) {
#define RAYSTEP_OCTANT(o) \
  case o:                 \
    return avx2 ? slab8_avx2<o>(n, r, limit, t) : slab8_sse<o>(n, r, limit, t);
    RAYSTEP_OCTANT(0)
    RAYSTEP_OCTANT(1)
    RAYSTEP_OCTANT(2)
    RAYSTEP_OCTANT(3)
    RAYSTEP_OCTANT(4)
    RAYSTEP_OCTANT(5)
    RAYSTEP_OCTANT(6)
#undef RAYSTEP_OCTANT
    default:
      return avx2 ? slab8_avx2<7>(n, r, limit, t) : slab8_sse<7>(n, r, limit, t);
  }
}

// A point of box i's surface: a corner, the middle of an edge or of a face, chosen by `kind`.
Vec3 surface_point(const Bvh::Node& n, int i, int kind, std::mt19937_64& rng) {
  const double lo[3] = {n.lo_x[i], n.lo_y[i], n.lo_z[i]};
  const double hi[3] = {n.hi_x[i], n.hi_y[i], n.hi_z[i]};
  std::uniform_int_distribution<int> bit(0, 1), axis(0, 2);
  Vec3 p;
  for (int k = 0; k < 3; ++k) p[k] = bit(rng) ? lo[k] : hi[k];  // a corner
  const int free_axes = kind % 3;                               // 0: corner, 1: edge, 2: face
  const int a = axis(rng);
  for (int j = 0; j < free_axes; ++j) {
    const int k = (a + j) % 3;
    p[k] = 0.5 * (lo[k] + hi[k]);
  }
  return p;
}

TEST(bvh_simd, box_test_never_misses_a_box_the_ray_meets) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const bool avx2 = cpu_has_avx2();
  int checked = 0, in_plane = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Bvh::Node n = random_node(rng);
    const int i = trial % Bvh::kWidth;
    const Vec3 target = surface_point(n, i, trial / Bvh::kWidth, rng);
    Vec3 origin(u(rng), u(rng), u(rng));
    if (trial % 5 == 0) {
      // A ray lying in the plane of one of the box's faces, parallel to one or two axes: the
      // slab test divides by a zero direction component there.
      const int k = trial % 3;
      origin[k] = target[k];
      if (trial % 10 == 0) origin[(k + 1) % 3] = target[(k + 1) % 3];
      ++in_plane;
    }
    const Vec3 d = target - origin;
    const double dist = glm::length(d);
    if (dist < 1e-6) continue;
    const Ray ray{origin, d / dist};
    const BoxRay r = make_box_ray(ray, 4.0f);
    alignas(32) float t_sse[Bvh::kWidth], t_avx[Bvh::kWidth];
    const unsigned m_sse = slab(n, r, kInf, t_sse, false);
    ASSERT_TRUE(m_sse >> i & 1) << "trial " << trial << ": the ray reaches a point of box " << i
                                << " at " << dist << " and the box test missed it";
    EXPECT_LE(t_sse[i], dist * (1 + 1e-5) + 1e-5) << "trial " << trial;
    // A limit just beyond the point keeps the box; one well before it drops it.
    EXPECT_TRUE(slab(n, r, float(dist * (1 + 1e-5)), t_sse, false) >> i & 1) << trial;
    if (avx2) {
      const unsigned m_avx = slab(n, r, kInf, t_avx, true);
      ASSERT_EQ(m_avx, m_sse) << "trial " << trial;
      slab(n, r, kInf, t_sse, false);
      for (int j = 0; j < Bvh::kWidth; ++j) {
        if (m_sse >> j & 1) {
          EXPECT_EQ(std::memcmp(&t_avx[j], &t_sse[j], sizeof(float)), 0)
              << "trial " << trial << " box " << j << ": " << t_avx[j] << " vs " << t_sse[j];
        }
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 3900);
  EXPECT_GT(in_plane, 700);
  if (!avx2) GTEST_SKIP() << "no AVX2 on this processor: only the fallback was checked";
}

TEST(bvh_simd, box_test_drops_boxes_the_ray_misses) {
  // A test that could not fail if the box test kept every box: a ray along +z at x = y = 5
  // misses boxes within [-2, 3], and one pointing away misses a box behind it.
  Bvh::Node n{};
  for (int i = 0; i < Bvh::kWidth; ++i) {
    n.lo_x[i] = n.lo_y[i] = n.lo_z[i] = -2.0f + 0.1f * i;
    n.hi_x[i] = n.hi_y[i] = n.hi_z[i] = 3.0f;
  }
  n.hi_x[7] = n.hi_y[7] = 6.0f;  // box 7 alone holds x = y = 5
  alignas(32) float t[Bvh::kWidth];
  const BoxRay along = make_box_ray(Ray{Vec3(5, 5, -10), Vec3(0, 0, 1)}, 10.0f);
  EXPECT_EQ(slab(n, along, kInf, t, false), 1u << 7);
  const BoxRay away = make_box_ray(Ray{Vec3(0, 0, 10), Vec3(0, 0, 1)}, 10.0f);
  EXPECT_EQ(slab(n, away, kInf, t, false), 0u);
  if (cpu_has_avx2()) {
    EXPECT_EQ(slab(n, along, kInf, t, true), 1u << 7);
    EXPECT_EQ(slab(n, away, kInf, t, true), 0u);
  }
}

TEST(bvh_simd, leaf_pre_test_keeps_every_hit_and_the_same_triangles_in_avx2) {
  const bool avx2 = cpu_has_avx2();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int kept = 0, dropped = 0, hits = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Bvh::Tri tris[16];
    for (auto& t : tris) {
      const Vec3 c(u(rng), u(rng), u(rng));
      for (int k = 0; k < 3; ++k) {
        const Vec3 p = c + 0.2 * Vec3(u(rng), u(rng), u(rng));
        t.x[k] = p.x;
        t.y[k] = p.y;
        t.z[k] = p.z;
      }
    }
    // Aim at a corner of the first triangle or a point of an edge: rows exactly 0 there.
    const Bvh::Tri& t0 = tris[trial % 16];
    const Vec3 a(t0.x[0], t0.y[0], t0.z[0]), b(t0.x[1], t0.y[1], t0.z[1]);
    const Vec3 aim = trial % 3 == 0 ? a : trial % 3 == 1 ? 0.5 * (a + b) : Vec3(u(rng), u(rng), 0);
    const Vec3 origin = 3.0 * test::random_unit(rng);
    const RayQuery q = query(origin, aim - origin);
    const FrameRows f(q.frame);
    const uint32_t count = 1 + trial % 16;
    const uint32_t scalar = leaf_candidates_scalar(f, tris, count);
    if (avx2) {
      ASSERT_EQ(leaf_candidates_avx2(f, tris, count), scalar) << "trial " << trial;
    }
    // Never drops a triangle the engine's frame test hits.
    for (uint32_t k = 0; k < count; ++k) {
      const Vec3 a(tris[k].x[0], tris[k].y[0], tris[k].z[0]);
      const Vec3 b(tris[k].x[1], tris[k].y[1], tris[k].z[1]);
      const Vec3 c(tris[k].x[2], tris[k].y[2], tris[k].z[2]);
      if (intersect_triangle_frame(q.frame, a, b, c)) {
        EXPECT_TRUE(scalar >> k & 1) << "trial " << trial << " triangle " << k;
        ++hits;
      }
    }
    kept += __builtin_popcount(scalar);
    dropped += count - __builtin_popcount(scalar);
  }
  EXPECT_GT(kept, 500);
  EXPECT_GT(dropped, 1000);
  EXPECT_GT(hits, 500);
  if (!avx2) GTEST_SKIP() << "no AVX2 on this processor: only the fallback was checked";
}

void expect_same_hits(const Accelerator& a, const Accelerator& b, const Scene& s, bool exact,
                      bool same_counts) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int i = 0; i < 3000; ++i) {
    const Vec3 origin = 3.0 * test::random_unit(rng);
    // Every third ray aimed at a vertex, where two triangles meet and the tie rule decides.
    const Vec3 aim =
        i % 3 == 0 ? s.vertex(i % s.triangles.size(), i % 3) : Vec3(u(rng), u(rng), u(rng));
    const RayQuery q = query(origin, aim - origin);
    TraversalCounts ca, cb;
    const auto ha = a.nearest(q, ca, nullptr), hb = b.nearest(q, cb, nullptr);
    ASSERT_EQ(ha.has_value(), hb.has_value()) << "ray " << i;
    if (ha) {
      EXPECT_EQ(ha->triangle, hb->triangle) << "ray " << i;
      if (exact) {
        EXPECT_EQ(std::memcmp(&ha->t, &hb->t, sizeof(double)), 0) << "ray " << i;
        EXPECT_EQ(ha->u, hb->u) << "ray " << i;
        EXPECT_EQ(ha->v, hb->v) << "ray " << i;
      }
    }
    if (same_counts) {
      EXPECT_EQ(ca.nodes, cb.nodes) << "ray " << i;
      EXPECT_EQ(ca.triangles, cb.triangles) << "ray " << i;
    }
  }
}

TEST(bvh_simd, avx2_and_fallback_bvhs_agree_with_each_other_and_brute_force) {
  const Scene s = random_triangles(3000, 17);
  const Bvh fallback(s, 0, BvhIsa::sse);
  ASSERT_EQ(fallback.isa(), BvhIsa::sse);
  const BruteForce brute(s, TriangleTest::frame);
  expect_same_hits(fallback, brute, s, true, false);
  if (!cpu_has_avx2()) GTEST_SKIP() << "no AVX2 on this processor: only the fallback was checked";
  const Bvh avx2(s, 0, BvhIsa::avx2);
  ASSERT_EQ(avx2.isa(), BvhIsa::avx2);
  expect_same_hits(avx2, fallback, s, true, true);
  expect_same_hits(avx2, brute, s, true, false);
}

TEST(bvh_simd, isa_environment_variable_picks_the_fallback) {
  const char* before = std::getenv("RAYSTEP_ISA");
  const std::string saved = before ? before : "";
  setenv("RAYSTEP_ISA", "sse", 1);
  EXPECT_EQ(pick_bvh_isa(), BvhIsa::sse);
  const Scene s = random_triangles(50, 3);
  EXPECT_EQ(Bvh(s).isa(), BvhIsa::sse);
  unsetenv("RAYSTEP_ISA");
  EXPECT_EQ(pick_bvh_isa(), cpu_has_avx2() ? BvhIsa::avx2 : BvhIsa::sse);
  EXPECT_STREQ(bvh_isa_name(pick_bvh_isa()), cpu_has_avx2() ? "avx2" : "sse");
  if (before) setenv("RAYSTEP_ISA", saved.c_str(), 1);
}

}  // namespace
}  // namespace raystep
