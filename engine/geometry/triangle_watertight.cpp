#include "geometry/triangle_watertight.hpp"

#include <cmath>
#include <utility>

namespace raystep {

ShearedRay::ShearedRay(const Ray& ray) : origin(ray.origin) {
  const Vec3& d = ray.direction;
  const Vec3 ad = glm::abs(d);
  kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
  kx = (kz + 1) % 3;
  ky = (kx + 1) % 3;
  // Keep the winding: swapping x and y when dz < 0 keeps the sign of the edge functions.
  if (d[kz] < 0.0) std::swap(kx, ky);
  sx = d[kx] / d[kz];
  sy = d[ky] / d[kz];
  sz = 1.0 / d[kz];
}

std::optional<TriangleHit> intersect_triangle_watertight(const ShearedRay& r, const Vec3& a,
                                                         const Vec3& b, const Vec3& c) {
  const Vec3 A = a - r.origin, B = b - r.origin, C = c - r.origin;
  const double ax = A[r.kx] - r.sx * A[r.kz], ay = A[r.ky] - r.sy * A[r.kz];
  const double bx = B[r.kx] - r.sx * B[r.kz], by = B[r.ky] - r.sy * B[r.kz];
  const double cx = C[r.kx] - r.sx * C[r.kz], cy = C[r.ky] - r.sy * C[r.kz];
  // Edge functions, as in the ray frame (named for the edge opposite each weight).
  const double u = cx * by - cy * bx;  // edge BC: weight of A
  const double v = ax * cy - ay * cx;  // edge CA: weight of B
  const double w = bx * ay - by * ax;  // edge AB: weight of C
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return std::nullopt;
  const double det = u + v + w;
  if (det == 0.0) return std::nullopt;
  const double az = r.sz * A[r.kz], bz = r.sz * B[r.kz], cz = r.sz * C[r.kz];
  const double t = (u * az + v * bz + w * cz) / det;
  if (!(t > 0.0)) return std::nullopt;
  return TriangleHit{t, v / det, w / det};
}

}  // namespace raystep
