#pragma once
// Lesson 2's modern twin: the watertight ray-triangle test (Woop, Benthin and Wald, 2013).
// It is the same 2-D test as in the ray frame, but the frame is reached by a shear instead of
// a rotation: translate to the origin, swap axes so the ray's largest component is z, then
// shear x and y so that the ray becomes the +Z axis:
//     x' = x - Sx z,  y' = y - Sy z,  with Sx = dx/dz, Sy = dy/dz.
// A shear is cheaper than a rotation (no square roots, two multiply-adds per coordinate) and
// is set up once per ray. Edge functions are computed and compared exactly as in
// intersect_triangle_in_frame, with the same tie rule, so it is watertight for the same reason.
#include "core/ray.hpp"
#include "geometry/triangle_hit.hpp"

namespace raystep {

// The per-ray constants of the shear, computed once and reused for every triangle.
struct ShearedRay {
  explicit ShearedRay(const Ray& ray);
  Vec3 origin;
  int kx, ky, kz;     // axis permutation: kz is the direction's largest component
  double sx, sy, sz;  // shear constants (sz = 1/dz scales z to distances)
};

std::optional<TriangleHit> intersect_triangle_watertight(const ShearedRay& ray, const Vec3& a,
                                                         const Vec3& b, const Vec3& c);

}  // namespace raystep
