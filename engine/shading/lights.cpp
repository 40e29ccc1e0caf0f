#include "shading/lights.hpp"

#include <algorithm>
#include <cmath>

namespace raystep {

double spot_factor(const Light& light, const Vec3& point) {
  if (light.type == LightType::omni) return 1.0;
  const Vec3 to_point = point - light.position;
  const double len = glm::length(to_point);
  if (len == 0.0) return 1.0;  // a point at the light itself
  const double cos_angle = std::clamp(glm::dot(to_point / len, light.direction), -1.0, 1.0);
  const double angle = std::acos(cos_angle);
  if (angle > light.cone) return 0.0;
  if (light.type == LightType::spot) return 1.0;
  return 1.0 - angle / light.cone;
}

}  // namespace raystep
