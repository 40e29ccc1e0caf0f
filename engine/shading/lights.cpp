#include "shading/lights.hpp"

#include <cmath>

namespace raystep {

double spot_factor(const Light& light, const Vec3& point) {
  if (light.type == LightType::omni) return 1.0;
  const Vec3 to_point = point - light.position;
  const double len = glm::length(to_point);
  if (len == 0.0) return 1.0;  // a point at the light itself
  // atan2 of the sine and cosine, not acos of the cosine: exact near the axis, where acos
  // would turn a rounding error of 1e-16 into an angle of 1e-8.
  const Vec3 u = to_point / len;
  const double angle =
      std::atan2(glm::length(glm::cross(u, light.direction)), glm::dot(u, light.direction));
  if (angle > light.cone) return 0.0;
  if (light.type == LightType::spot) return 1.0;
  return 1.0 - angle / light.cone;
}

}  // namespace raystep
