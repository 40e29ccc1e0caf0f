#pragma once
// Lights are points that are never drawn (SPEC section 1).
#include "core/color.hpp"

namespace raystep {

enum class LightType {
  omni,          // shines in all directions
  spot,          // inside a cone of half-angle `cone` about `direction`, hard edge
  spot_falloff,  // the same cone, full on the axis, falling linearly in angle to 0 at the edge
};

// The type as the scene file and the ray tree spell it ("omni", "spot", "spot_falloff").
inline const char* light_type_name(LightType t) {
  switch (t) {
    case LightType::omni:
      return "omni";
    case LightType::spot:
      return "spot";
    case LightType::spot_falloff:
      return "spot_falloff";
  }
  return "";
}

struct Light {
  LightType type = LightType::omni;
  Vec3 position{0.0};
  Vec3 direction{0.0, -1.0, 0.0};  // unit; used by spots only
  double cone = 0.5;               // Lim, the half-angle in radians, in (0, pi/2]
  Color intensity{1.0};            // per channel, in [0,1]
};

}  // namespace raystep
