#pragma once
// The BVH's box test: one ray against the eight boxes of a node (accel/bvh.hpp), in two
// versions that give the same bits:
//   slab8_sse  - a plain loop over the eight, which the compiler turns into SSE on its own
//                (every x86-64 has SSE2: the fallback);
//   slab8_avx2 - the same arithmetic written with AVX2 intrinsics, eight boxes per instruction,
//                in a function compiled for AVX2 alone (the build itself uses no -march).
// Which one a Bvh uses is chosen when it is built (BvhIsa, pick_bvh_isa in bvh.hpp): AVX2 when
// the processor has it, unless RAYSTEP_ISA=sse asks for the fallback.
//
// Both compute, per box and per axis, (plane - origin) * (1 / direction) in float: no fused
// multiply-add (it would round differently), and max/min written as `a > b ? a : b` /
// `a < b ? a : b`, which is what the AVX instructions do (NaN and signed zeros included), so
// the two versions meet the same boxes and the traversal visits the same nodes.
#include "accel/bvh.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define RAYSTEP_X86 1
#endif

namespace raystep {

// The ray as the boxes see it: float, widened by `pad` (a bound on the float rounding of the
// ray and the planes), folded into the origin: near planes use o -+ pad, far ones o +- pad.
// Which plane of each axis is near depends on the direction's signs, its octant: the
// traversal is compiled once per octant, so that choice costs nothing per box.
struct BoxRay {
  // Each value eight times over, so that the eight boxes of a node are tested against it in
  // one instruction (or one loop the compiler vectorises).
  alignas(32) float inv[3][Bvh::kWidth];
  alignas(32) float o_near[3][Bvh::kWidth];
  alignas(32) float o_far[3][Bvh::kWidth];
  float pad;
  int octant;  // bit k set: direction k negative
};

BoxRay make_box_ray(const Ray& r, float scene_scale);

// Which of a node's boxes the ray meets before `limit` (bit i for box i), and the distance at
// which it enters each (t_entry[i], meaningful where bit i is set). kOctant: the ray's octant.
template <int kOctant>
unsigned slab8_sse(const Bvh::Node& n, const BoxRay& r, float limit, float* t_entry);
// The near and far planes of each axis for a ray of this octant.
template <int kOctant>
struct Planes {
  const float *near_x, *far_x, *near_y, *far_y, *near_z, *far_z;
  explicit Planes(const Bvh::Node& n) {
    constexpr bool nx = kOctant & 1, ny = kOctant & 2, nz = kOctant & 4;
    near_x = nx ? n.hi_x : n.lo_x;
    far_x = nx ? n.lo_x : n.hi_x;
    near_y = ny ? n.hi_y : n.lo_y;
    far_y = ny ? n.lo_y : n.hi_y;
    near_z = nz ? n.hi_z : n.lo_z;
    far_z = nz ? n.lo_z : n.hi_z;
  }
};

// Defined here, not in bvh_boxes.cpp, so that the traversal compiled for AVX2 inlines it.
#ifdef RAYSTEP_X86
// (plane - o) * inv for eight boxes.
RAYSTEP_TARGET_AVX2 inline __m256 plane_t(const float* plane, const float* o, const float* inv) {
  return _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(plane), _mm256_load_ps(o)),
                       _mm256_load_ps(inv));
}

// The same steps as slab8_sse, eight boxes per instruction. Compiled for AVX2 only (not FMA:
// a fused multiply-add would round (plane - o) * inv differently from the fallback).
template <int kOctant>
RAYSTEP_TARGET_AVX2 inline unsigned slab8_avx2(const Bvh::Node& n, const BoxRay& r, float limit,
                                               float* t_entry) {
  const Planes<kOctant> p(n);
  const __m256 tx0 = plane_t(p.near_x, r.o_near[0], r.inv[0]);
  const __m256 ty0 = plane_t(p.near_y, r.o_near[1], r.inv[1]);
  const __m256 tz0 = plane_t(p.near_z, r.o_near[2], r.inv[2]);
  const __m256 tx1 = plane_t(p.far_x, r.o_far[0], r.inv[0]);
  const __m256 ty1 = plane_t(p.far_y, r.o_far[1], r.inv[1]);
  const __m256 tz1 = plane_t(p.far_z, r.o_far[2], r.inv[2]);
  const __m256 entry =
      _mm256_max_ps(_mm256_max_ps(tx0, ty0), _mm256_max_ps(tz0, _mm256_setzero_ps()));
  const __m256 exit =
      _mm256_min_ps(_mm256_min_ps(tx1, ty1), _mm256_min_ps(tz1, _mm256_set1_ps(limit)));
  _mm256_storeu_ps(t_entry, entry);
  return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(entry, exit, _CMP_LE_OQ)));
}

#else
// Not an x86: there is no AVX2 version; the fallback answers (pick_bvh_isa never picks it).
template <int kOctant>
unsigned slab8_avx2(const Bvh::Node& n, const BoxRay& r, float limit, float* t_entry) {
  return slab8_sse<kOctant>(n, r, limit, t_entry);
}
#endif

// Does this processor run AVX2 code (the CPUID bits, and the OS saving the AVX registers)?
bool cpu_has_avx2();

}  // namespace raystep
