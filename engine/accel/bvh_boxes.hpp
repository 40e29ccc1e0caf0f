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
#if defined(__x86_64__) || defined(__i386__)
#define RAYSTEP_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define RAYSTEP_TARGET_AVX2
#endif
template <int kOctant>
RAYSTEP_TARGET_AVX2 unsigned slab8_avx2(const Bvh::Node& n, const BoxRay& r, float limit,
                                        float* t_entry);

// Does this processor run AVX2 code (the CPUID bits, and the OS saving the AVX registers)?
bool cpu_has_avx2();

}  // namespace raystep
