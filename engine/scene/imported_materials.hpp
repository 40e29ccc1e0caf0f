#pragma once
// A mesh file's own materials, put into the scene the tracer sees (build_scene): each becomes a
// Material of Scene::materials, and its texture an entry of Scene::textures. A texture the file
// names is resolved relative to the mesh file's folder; one stored inside the file (a .glb's, a
// data URI's) is written to a temporary file and read back; both are decoded by read_image with
// the limits of any texture (docs/scene-format.md, "Limits").
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/mesh_material.hpp"
#include "scene/scene.hpp"

namespace raystep {

// Adds `imported`'s materials to `scene`, named "FILE: NAME", and returns the scene's index of
// each, in order (one raystep default material when the file has none). `textures` maps the
// paths of the textures loaded so far to their index in Scene::textures, so that each file is
// read once. Throws InputError naming `mesh_path` and the material when a texture is missing
// or cannot be read.
std::vector<uint32_t> add_imported_materials(const ImportedMesh& imported,
                                             const std::string& mesh_path, Scene& scene,
                                             std::map<std::string, int>& textures);

// The refraction index the file gives its object: that of its first material that lets light
// through and has one. Several different ones are noted in `notes`: an object has one index.
std::optional<double> imported_refraction_index(const ImportedMesh& imported,
                                                std::vector<std::string>* notes);

}  // namespace raystep
