#include "scene/imported_materials.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <new>

#include "core/error.hpp"
#include "core/image.hpp"
#include "core/temp_file.hpp"
#include "scene/limits.hpp"

namespace raystep {

namespace fs = std::filesystem;

namespace {

std::string as_quoted(const std::string& s) { return "'" + excerpt(s, 200) + "'"; }

// read_image, with its failure told as the mesh file's: which material, which texture.
Image read_texture(const std::string& file, const std::string& mesh_path, const std::string& place,
                   const std::string& told_as) {
  try {
    // The limits are checked from the file's header, before the pixels are read.
    return read_image(file, limits::kMaxTextureSide, limits::kMaxTextureBytes);
  } catch (const InputError& e) {
    throw InputError(mesh_path, place, e.expected(),
                     told_as + (e.place().empty() ? "" : " at " + e.place()) + ": " + e.found());
  } catch (const std::bad_alloc&) {
    throw InputError(mesh_path, place,
                     "a texture that fits in memory (at most " +
                         std::to_string(limits::kMaxTextureSide) + " texels a side)",
                     told_as + ": out of memory while reading it");
  }
}

// An extension for the temporary file, for whoever looks at it: from the first bytes, as
// read_image recognises them, or from assimp's hint.
std::string extension_of(const EmbeddedTexture& t) {
  const auto& b = t.bytes;
  if (b.size() >= 4 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') return "png";
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "jpg";
  const bool plain = !t.format_hint.empty() && t.format_hint.size() <= 8 &&
                     std::all_of(t.format_hint.begin(), t.format_hint.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c));
                     });
  return plain ? t.format_hint : "img";
}

// The texture stored inside the mesh file, decoded from a temporary file of the system's
// temporary folder (read_image reads files), which is gone once it is read. Its name in
// messages and ray trees is the mesh file's, with the texture's number.
Texture embedded_texture(const EmbeddedTexture& t, int number, const std::string& mesh_path,
                         const std::string& place) {
  const std::string name = "raystep-" + fs::path(mesh_path).stem().string() + "-texture-" +
                           std::to_string(number) + "." + extension_of(t);
  const TempFile file((fs::temp_directory_path() / name).string());  // never committed
  {
    std::ofstream out(file.path(), std::ios::binary);
    out.write(reinterpret_cast<const char*>(t.bytes.data()), std::streamsize(t.bytes.size()));
    if (!out.flush()) {
      throw InputError(mesh_path, place, "room in the temporary folder for its embedded texture",
                       "an error while writing " + as_quoted(file.path()));
    }
  }
  Texture texture;
  texture.path = mesh_path + " (embedded texture " + std::to_string(number) + ")";
  texture.image = read_texture(file.path(), mesh_path, place,
                               "the embedded texture " + std::to_string(number) + " (" +
                                   std::to_string(t.bytes.size()) + " bytes)");
  return texture;
}

}  // namespace

std::vector<uint32_t> add_imported_materials(const ImportedMesh& imported,
                                             const std::string& mesh_path, Scene& scene,
                                             std::map<std::string, int>& textures) {
  const std::string file_name = fs::path(mesh_path).filename().string();
  std::vector<uint32_t> index;
  if (imported.materials.empty()) {
    Material m;
    m.name = file_name + ": default";
    index.push_back(static_cast<uint32_t>(scene.materials.size()));
    scene.materials.push_back(m);
    return index;
  }
  std::map<int, int> embedded;  // ImportedMesh::textures -> Scene::textures
  for (size_t i = 0; i < imported.materials.size(); ++i) {
    const MeshMaterial& mm = imported.materials[i];
    Material m = mm.material;
    const std::string place = file_material_place(m.name, i);
    m.name = file_name + ": " + (m.name.empty() ? "material " + std::to_string(i) : m.name);
    if (mm.embedded_texture >= 0) {
      auto it = embedded.find(mm.embedded_texture);
      if (it == embedded.end()) {
        scene.textures.push_back(embedded_texture(imported.textures[mm.embedded_texture],
                                                  mm.embedded_texture, mesh_path, place));
        it = embedded.emplace(mm.embedded_texture, int(scene.textures.size() - 1)).first;
      }
      m.texture = it->second;
    } else if (!mm.texture.empty()) {
      // Named relative to the mesh file; a path written on Windows has backslashes.
      std::string named = mm.texture;
      std::replace(named.begin(), named.end(), '\\', '/');
      const fs::path p(named);
      const std::string path =
          p.is_absolute() ? named
                          : (fs::path(mesh_path).parent_path() / p).lexically_normal().string();
      auto it = textures.find(path);
      if (it == textures.end()) {
        Texture t;
        t.path = path;
        t.image = read_texture(path, mesh_path, place,
                               "texture " + as_quoted(mm.texture) +
                                   (path == mm.texture ? "" : " (" + as_quoted(path) + ")"));
        scene.textures.push_back(std::move(t));
        it = textures.emplace(path, int(scene.textures.size() - 1)).first;
      }
      m.texture = it->second;
    }
    index.push_back(static_cast<uint32_t>(scene.materials.size()));
    scene.materials.push_back(m);
  }
  return index;
}

std::optional<double> imported_refraction_index(const ImportedMesh& imported,
                                                std::vector<std::string>* notes) {
  std::optional<double> first;
  for (const auto& mm : imported.materials) {
    if (!mm.refraction_index || !(mm.material.kt > 0.0)) continue;
    if (!first) {
      first = mm.refraction_index;
    } else if (*mm.refraction_index != *first && notes) {
      notes->push_back(
          "transparent materials of different indices of refraction (an object has one: the "
          "first is used)");
      break;
    }
  }
  return first;
}

}  // namespace raystep
