#pragma once
// The BVH's leaf test, first part: steps 1 to 3 of the engine's frame test
// (geometry/triangle_frame.cpp) on every triangle of a leaf, which reject a triangle lying
// wholly on one side of the plane x = 0 (then y = 0) of the ray's frame, then one whose edges
// do not surround the ray. Every triangle a ray misses ends there but for the rare one in the
// ray's plane or behind it; the candidates left go through the whole exact test.
//
// A triangle's corners are stored by coordinate (Bvh::Tri: the three x, the three y, the three
// z), so that one row of the ray's frame transforms the three corners in one AVX2 instruction
// per term, three lanes of four (the fourth is loaded as 0 and ignored). The arithmetic is the
// engine's: in double, m0 * x + m1 * y + m2 * z + m3 left to right, no fused multiply-add, so
// each transformed coordinate has the same bits as in the scalar test and the candidates are
// exactly those the scalar test would keep: the BVH's answers stay brute force's.
#include <cstdint>

#include "accel/bvh.hpp"
#include "accel/bvh_boxes.hpp"

namespace raystep {

// The ray's frame (3x4, row-major), copied out of the Frame once per ray.
struct FrameRows {
  double m[12];
  explicit FrameRows(const Frame& f) {
    for (int i = 0; i < 12; ++i) m[i] = f.elements()[i];
  }
};

// Bit k set: triangle tris[k] (k < count <= 16) survives steps 1 to 3.
uint32_t leaf_candidates_scalar(const FrameRows& f, const Bvh::Tri* tris, uint32_t count);
RAYSTEP_TARGET_AVX2 uint32_t leaf_candidates_avx2(const FrameRows& f, const Bvh::Tri* tris,
                                                  uint32_t count);

}  // namespace raystep
