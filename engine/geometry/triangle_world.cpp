#include "geometry/triangle_world.hpp"

namespace raystep {

std::optional<TriangleHit> intersect_triangle_world(const Ray& ray, const Vec3& a, const Vec3& b,
                                                    const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0) return std::nullopt;  // the ray is parallel to the plane
  const double inv = 1.0 / det;
  const Vec3 s = ray.origin - a;
  const double u = glm::dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Vec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.direction, q) * inv;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = glm::dot(e2, q) * inv;
  if (!(t > 0.0)) return std::nullopt;
  return TriangleHit{t, u, v};
}

}  // namespace raystep
