#pragma once
// The accelerators a render can choose from (--accel).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/named_values.hpp"

namespace raystep {

enum class AccelKind {
  automatic,  // brute force at stages primary and frames, spheres at hierarchies, else bvh
  brute,
  spheres,
  bvh,
  embree,
};

// The names --accel and the ray tree use; each accelerator's name() is its kind's name. A
// tree records the accelerator that ran, so it is never "auto".
inline constexpr NameTable<AccelKind, 5> kAccelNames = {{
    {AccelKind::automatic, "auto"},
    {AccelKind::brute, "brute"},
    {AccelKind::spheres, "spheres"},
    {AccelKind::bvh, "bvh"},
    {AccelKind::embree, "embree"},
}};
constexpr const char* accel_name(AccelKind k) { return name_in(kAccelNames, k); }
inline std::optional<AccelKind> parse_accel(std::string_view name) {
  return value_in(kAccelNames, name);
}
inline std::vector<std::string> accel_names() { return names_in(kAccelNames); }

}  // namespace raystep
