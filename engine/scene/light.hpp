#pragma once
// Lights are points that are never drawn (SPEC section 1).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/color.hpp"
#include "core/named_values.hpp"

namespace raystep {

enum class LightType {
  omni,          // shines in all directions
  spot,          // inside a cone of half-angle `cone` about `direction`, hard edge
  spot_falloff,  // the same cone, full on the axis, falling linearly in angle to 0 at the edge
};

// The type as the scene file and the ray tree spell it.
inline constexpr NameTable<LightType, 3> kLightTypeNames = {{
    {LightType::omni, "omni"},
    {LightType::spot, "spot"},
    {LightType::spot_falloff, "spot_falloff"},
}};
constexpr const char* light_type_name(LightType t) { return name_in(kLightTypeNames, t); }
inline std::optional<LightType> parse_light_type(std::string_view name) {
  return value_in(kLightTypeNames, name);
}
inline std::vector<std::string> light_type_names() { return names_in(kLightTypeNames); }

struct Light {
  LightType type = LightType::omni;
  Vec3 position{0.0};
  Vec3 direction{0.0, -1.0, 0.0};  // unit; used by spots only
  double cone = 0.5;               // Lim, the half-angle in radians, in (0, pi/2]
  Color intensity{1.0};            // per channel, in [0,1]
};

}  // namespace raystep
