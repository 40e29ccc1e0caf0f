#include "render/stage.hpp"

#include <array>

namespace raystep {

namespace {
constexpr std::array<std::string_view, 7> kNames = {
    "primary", "frames", "reflection", "refraction", "shading", "shadows", "hierarchies"};
}

std::string_view stage_name(Stage s) { return kNames[static_cast<size_t>(s)]; }

std::optional<Stage> parse_stage(std::string_view name) {
  for (size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Stage>(i);
  }
  return std::nullopt;
}

const char* stage_names_list() {
  return "primary, frames, reflection, refraction, shading, shadows, hierarchies";
}

}  // namespace raystep
