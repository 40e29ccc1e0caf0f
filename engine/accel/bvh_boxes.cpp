#include "accel/bvh_boxes.hpp"

#include <algorithm>
#include <cmath>

namespace raystep {

BoxRay make_box_ray(const Ray& r, float scene_scale) {
  BoxRay b;
  const double size = std::max({std::abs(r.origin.x), std::abs(r.origin.y), std::abs(r.origin.z)});
  b.pad = 1e-6f * (static_cast<float>(size) + scene_scale) + 1e-30f;
  b.octant = 0;
  for (int k = 0; k < 3; ++k) {
    float d = static_cast<float>(r.direction[k]);
    // A zero component would give an infinite inverse, and 0 * inf is NaN on a box plane
    // through the origin: the smallest direction still gives finite distances.
    if (std::abs(d) < 1e-20f) d = std::copysign(1e-20f, d);
    const float inv = 1.0f / d;
    const float o = static_cast<float>(r.origin[k]);
    const bool neg = std::signbit(d);
    for (int i = 0; i < Bvh::kWidth; ++i) {
      b.inv[k][i] = inv;
      b.o_near[k][i] = neg ? o - b.pad : o + b.pad;
      b.o_far[k][i] = neg ? o + b.pad : o - b.pad;
    }
    b.octant |= neg << k;
  }
  return b;
}

namespace {

// The AVX instructions' max and min, operand order included.
inline float max_ps(float a, float b) { return a > b ? a : b; }
inline float min_ps(float a, float b) { return a < b ? a : b; }

}  // namespace

// Not inlined on purpose: GCC 12 turns the loop into SSE instructions only in a function of
// its own (inlined into the traversal, it stays scalar and the traversal is slower).
template <int kOctant>
__attribute__((noinline)) unsigned slab8_sse(const Bvh::Node& n, const BoxRay& r, float limit,
                                             float* __restrict t_entry) {
  const Planes<kOctant> p(n);
  float t_exit[Bvh::kWidth];
  for (int i = 0; i < Bvh::kWidth; ++i) {
    const float tx0 = (p.near_x[i] - r.o_near[0][i]) * r.inv[0][i];
    const float ty0 = (p.near_y[i] - r.o_near[1][i]) * r.inv[1][i];
    const float tz0 = (p.near_z[i] - r.o_near[2][i]) * r.inv[2][i];
    const float tx1 = (p.far_x[i] - r.o_far[0][i]) * r.inv[0][i];
    const float ty1 = (p.far_y[i] - r.o_far[1][i]) * r.inv[1][i];
    const float tz1 = (p.far_z[i] - r.o_far[2][i]) * r.inv[2][i];
    t_entry[i] = max_ps(max_ps(tx0, ty0), max_ps(tz0, 0.0f));
    t_exit[i] = min_ps(min_ps(tx1, ty1), min_ps(tz1, limit));
  }
  unsigned mask = 0;
  for (int i = 0; i < Bvh::kWidth; ++i) mask |= unsigned(t_entry[i] <= t_exit[i]) << i;
  return mask;
}

#ifdef RAYSTEP_X86

bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}

#else

bool cpu_has_avx2() { return false; }

#endif

#define RAYSTEP_SLAB8(octant) \
  template unsigned slab8_sse<octant>(const Bvh::Node&, const BoxRay&, float, float*);

RAYSTEP_SLAB8(0)
RAYSTEP_SLAB8(1)
RAYSTEP_SLAB8(2)
RAYSTEP_SLAB8(3)
RAYSTEP_SLAB8(4)
RAYSTEP_SLAB8(5)
RAYSTEP_SLAB8(6)
RAYSTEP_SLAB8(7)
#undef RAYSTEP_SLAB8

}  // namespace raystep
