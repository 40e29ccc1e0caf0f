#pragma once
// Lesson 3: the law of reflection. For a unit incident direction I and unit normal N
// (either orientation), the mirror direction is R = I - 2 (N.I) N: the component along N is
// reversed, the tangential one kept, so the angle of reflection equals the angle of incidence.
//
// In the ray's own frame the incident ray is I = (0, 0, 1), so N.I = Nz and
//   R = (-2 Nx Nz, -2 Ny Nz, 1 - 2 Nz^2),
// which is how the original builds it: no dot product, six multiplications.
#include "core/vec.hpp"

namespace raystep {

inline Vec3 reflect(const Vec3& i, const Vec3& n) { return i - 2.0 * glm::dot(n, i) * n; }

inline Vec3 reflect_in_frame(const Vec3& n) {
  return {-2.0 * n.x * n.z, -2.0 * n.y * n.z, 1.0 - 2.0 * n.z * n.z};
}

}  // namespace raystep
