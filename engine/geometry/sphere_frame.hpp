#pragma once
// The bounding-sphere test in the ray frame (SPEC 3, used by the hierarchy of lesson 7).
// With the centre transformed to (cx, cy, cz), the +Z axis passes within R of it when
// cx^2 + cy^2 <= R^2; the sphere is not wholly behind the ray's origin when cz + R > 0.
#include "core/frame.hpp"

namespace raystep {

inline bool ray_frame_hits_sphere(const Vec3& center_in_frame, double radius) {
  const Vec3& c = center_in_frame;
  return c.x * c.x + c.y * c.y <= radius * radius && c.z + radius > 0.0;
}

inline bool ray_frame_hits_sphere(const Frame& frame, const Vec3& center, double radius) {
  return ray_frame_hits_sphere(frame.apply_point(center), radius);
}

}  // namespace raystep
