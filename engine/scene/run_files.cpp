#include "scene/run_files.hpp"

#include <string>

#include "scene/build.hpp"
#include "scene/mesh_named_files.hpp"

namespace raystep {

std::vector<RunFile> input_files(const SceneDescription& d) {
  std::vector<RunFile> files = {{d.file, "the scene file"}};
  for (size_t i = 0; i < d.objects.size(); ++i) {
    if (const auto* f = std::get_if<MeshFile>(&d.objects[i].geometry)) {
      const std::string mesh = resolve_scene_path(d, f->path);
      const std::string place = "/objects/" + std::to_string(i) + "/mesh/file";
      files.push_back({mesh, "a mesh of the scene (" + place + ")"});
      // Its material libraries and textures are read only when the object takes its materials
      // from the file.
      if (!d.objects[i].uses_mesh_materials()) continue;
      for (const auto& named : files_named_by_mesh(mesh)) {
        files.push_back({named, "a file the mesh of " + place + " names"});
      }
    }
  }
  for (size_t i = 0; i < d.materials.size(); ++i) {
    if (d.materials[i].texture.empty()) continue;
    files.push_back({resolve_scene_path(d, d.materials[i].texture),
                     "a texture of the scene (/materials/" + std::to_string(i) + "/texture)"});
  }
  return files;
}

std::vector<RunFile> textures_read(const Scene& scene) {
  std::vector<RunFile> files;
  for (const auto& texture : scene.textures) {
    files.push_back({texture.path, "a texture the scene reads"});
  }
  return files;
}

}  // namespace raystep
