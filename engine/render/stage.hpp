#pragma once
// The engine grows through the lessons; --stage switches its features on in lesson order, and
// each stage includes everything before it (docs/architecture.md, "Stages").
#include <optional>
#include <string>
#include <string_view>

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

std::string_view stage_name(Stage s);
std::optional<Stage> parse_stage(std::string_view name);
const char* stage_names_list();  // "primary, frames, ..." for help and errors

inline bool at_least(Stage s, Stage feature) { return static_cast<int>(s) >= static_cast<int>(feature); }

}  // namespace raystep
