#pragma once
// From a description to the scene the tracer sees: meshes generated or imported, placed by
// their transforms, given normals where they lack them, flattened into one triangle array.
#include <string>
#include <vector>

#include "scene/description.hpp"
#include "scene/scene.hpp"

namespace raystep {

// Throws InputError naming the scene file and the JSON pointer of the object at fault.
// Zero-area triangles are dropped; `warnings` receives one line counting them.
Scene build_scene(const SceneDescription& description,
                  std::vector<std::string>* warnings = nullptr);

// Mesh and texture paths are relative to the scene file's folder.
std::string resolve_scene_path(const SceneDescription& description, const std::string& path);

}  // namespace raystep
