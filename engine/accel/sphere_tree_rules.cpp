#include "accel/sphere_tree_rules.hpp"

#include <algorithm>
#include <limits>

namespace raystep {

BoundingSphere triangle_bounding_sphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 center = (glm::min(a, glm::min(b, c)) + glm::max(a, glm::max(b, c))) * 0.5;
  const double r =
      std::max({glm::length(a - center), glm::length(b - center), glm::length(c - center)});
  return {center, r};
}

BoundingSphere enclosing_sphere(const std::vector<BoundingSphere>& spheres) {
  Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& s : spheres) {
    lo = glm::min(lo, s.center - s.radius);
    hi = glm::max(hi, s.center + s.radius);
  }
  const Vec3 center = (lo + hi) * 0.5;
  double r = 0.0;
  for (const auto& s : spheres) r = std::max(r, glm::length(s.center - center) + s.radius);
  return {center, r};
}

int octant_of(const Vec3& p, const Vec3& center) {
  return (p.x > center.x ? 1 : 0) | (p.y > center.y ? 2 : 0) | (p.z > center.z ? 4 : 0);
}

}  // namespace raystep
