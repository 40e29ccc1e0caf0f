#pragma once
// The engine grows through the lessons; --stage switches its features on in lesson order, and
// each stage includes everything before it (docs/architecture.md, "Stages").
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/named_values.hpp"

namespace raystep {

enum class Stage {
  primary,      // lesson 1: a ray through each pixel centre, nearest hit, unlit colour
  frames,       // lesson 2: the same image, found in local ray frames
  reflection,   // lesson 3: mirror rays, recursion to --depth
  refraction,   // lesson 4: transmitted rays, Snell, Fresnel, the two transparency models
  shading,      // lesson 5: Whitted ambient, diffuse and specular; lights; Phong normals; textures
  shadows,      // lesson 6: shadow feelers through transparent blockers
  hierarchies,  // lesson 7: the same image as `shadows`, through the bounding-sphere tree
};

// The names --stage, the ray tree and the lessons give the stages, in lesson order.
inline constexpr NameTable<Stage, 7> kStageNames = {{
    {Stage::primary, "primary"},
    {Stage::frames, "frames"},
    {Stage::reflection, "reflection"},
    {Stage::refraction, "refraction"},
    {Stage::shading, "shading"},
    {Stage::shadows, "shadows"},
    {Stage::hierarchies, "hierarchies"},
}};
constexpr const char* stage_name(Stage s) { return name_in(kStageNames, s); }
inline std::optional<Stage> parse_stage(std::string_view name) {
  return value_in(kStageNames, name);
}
inline std::vector<std::string> stage_names() { return names_in(kStageNames); }

inline bool at_least(Stage s, Stage feature) {
  return static_cast<int>(s) >= static_cast<int>(feature);
}

}  // namespace raystep
