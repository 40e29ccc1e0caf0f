#include "scene/build.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <new>
#include <set>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "scene/imported_materials.hpp"
#include "scene/limits.hpp"
#include "scene/mesh_import.hpp"
#include "scene/sandbox.hpp"
#include "scene/shapes.hpp"
#include "scene/transform.hpp"

namespace raystep {

namespace fs = std::filesystem;

std::string resolve_scene_path(const SceneDescription& d, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute() || d.file.empty()) return path;
  return (fs::path(d.file).parent_path() / p).lexically_normal().string();
}

namespace {

std::string object_place(size_t i) { return "/objects/" + std::to_string(i); }

Mesh inline_mesh(const InlineMesh& in, const std::map<std::string, uint32_t>& local_material,
                 const std::string& file, const std::string& place) {
  Mesh m;
  m.vertices.resize(in.vertices.size());
  for (size_t i = 0; i < in.vertices.size(); ++i) {
    m.vertices[i].position = in.vertices[i];
    if (!in.normals.empty()) m.vertices[i].normal = in.normals[i];
    if (!in.uvs.empty()) m.vertices[i].uv = in.uvs[i];
  }
  m.has_normals = !in.normals.empty();
  std::set<std::array<uint32_t, 3>> seen;
  for (size_t t = 0; t < in.triangles.size(); ++t) {
    if ((t & 0xffff) == 0xffff && interrupt_requested())
      throw InputError(file, place + "/mesh", "the scene to be built", "interrupted");
    const auto& tri = in.triangles[t];
    const std::string at = place + "/mesh/triangles/" + std::to_string(t);
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      throw InputError(file, at, "three different vertex indices",
                       "[" + std::to_string(tri[0]) + ", " + std::to_string(tri[1]) + ", " +
                           std::to_string(tri[2]) + "]");
    }
    auto sorted = tri;
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) {
      throw InputError(file, at, "a triangle not listed before", "a duplicate");
    }
  }
  m.triangles = in.triangles;
  for (const auto& name : in.triangle_materials)
    m.triangle_material.push_back(local_material.at(name));
  return m;
}

}  // namespace

Scene build_scene(const SceneDescription& d, std::vector<std::string>* warnings) {
  Scene scene;
  scene.camera = make_camera(d.camera);
  scene.background = d.background;
  scene.ambient = d.ambient;
  // Vectors are kept in the description as written (so saving gives back the same file) and
  // made unit here.
  const glm::dmat4 scene_move = transform_matrix(d.scene_move.transform);
  for (const auto& l : d.lights) {
    Light light = l.light;
    light.direction = glm::normalize(light.direction);
    if (d.scene_move.move_lights) apply_transform(scene_move, light);
    check_world_extent(light, d.file, "/lights/" + std::to_string(scene.lights.size()));
    scene.lights.push_back(light);
  }

  // Materials, with their textures loaded once per file.
  std::map<std::string, uint32_t> material_index;
  std::map<std::string, int> texture_index;
  for (size_t i = 0; i < d.materials.size(); ++i) {
    Material m = d.materials[i].material;
    if (!d.materials[i].texture.empty()) {
      const std::string path = resolve_scene_path(d, d.materials[i].texture);
      auto it = texture_index.find(path);
      if (it == texture_index.end()) {
        Image image;
        const std::string at = "/materials/" + std::to_string(i) + "/texture";
        try {
          // The limits are checked from the file's header, before the pixels are read.
          image = read_image(path, limits::kMaxTextureSide, limits::kMaxTextureBytes);
        } catch (const InputError& e) {
          throw InputError(
              d.file, at, e.expected(),
              "'" + path + "'" + (e.place().empty() ? "" : " at " + e.place()) + ": " + e.found());
        } catch (const std::bad_alloc&) {
          throw InputError(d.file, at,
                           "a texture that fits in memory (at most " +
                               std::to_string(limits::kMaxTextureSide) + " texels a side)",
                           "'" + path + "': out of memory while reading it");
        }
        scene.textures.push_back({path, std::move(image)});
        it = texture_index.emplace(path, int(scene.textures.size() - 1)).first;
      }
      m.texture = it->second;
    }
    material_index[m.name] = static_cast<uint32_t>(scene.materials.size());
    scene.materials.push_back(m);
  }
  // An object may override its material's smooth flag; it then uses a variant of it.
  // Variants are keyed by (material, flag), apart from the user's names, so no name a user
  // chooses can be mistaken for one.
  std::map<std::pair<uint32_t, bool>, uint32_t> variants;
  auto variant = [&](uint32_t base, bool smooth) {
    if (scene.materials[base].smooth == smooth) return base;
    auto it = variants.find({base, smooth});
    if (it != variants.end()) return it->second;
    Material m = scene.materials[base];
    m.name += smooth ? " (smooth)" : " (flat)";
    m.smooth = smooth;
    scene.materials.push_back(m);
    return variants[{base, smooth}] = static_cast<uint32_t>(scene.materials.size() - 1);
  };

  size_t degenerate = 0;
  std::set<std::string> warned_meshes;  // what a mesh file's materials lack, said once per file
  for (size_t i = 0; i < d.objects.size(); ++i) {
    const ObjectDescription& od = d.objects[i];
    const std::string place = object_place(i);
    // The object's local materials: 0 is its own, 1 a checker plane's second colour, and an
    // inline mesh's per-triangle names in the order they first appear; or, for a mesh file
    // without a material of the scene, the file's materials in its order.
    std::vector<uint32_t> local;
    std::map<std::string, uint32_t> local_of_name;
    if (!od.uses_mesh_materials()) {
      local.push_back(material_index.at(od.material));
      local_of_name.emplace(od.material, 0);
    }
    double refraction_index = od.index();

    Mesh mesh;
    if (const auto* f = std::get_if<MeshFile>(&od.geometry)) {
      const std::string path = resolve_scene_path(d, f->path);
      const int64_t room = limits::kMaxTriangles - static_cast<int64_t>(scene.triangles.size());
      try {
        if (!od.uses_mesh_materials()) {
          mesh = std::move(import_mesh(path, room).mesh);
        } else {
          ImportedMesh imported =
              import_mesh(path, room, kImportTimeoutSeconds, MeshSurfaces::imported);
          local = add_imported_materials(imported, path, scene, texture_index);
          // The file's index of refraction, unless the scene gives one (or a dispersion).
          std::vector<std::string> notes = imported.unmapped;
          const auto index = imported_refraction_index(imported, &notes);
          if (index && !od.refraction_index && !od.dispersion) refraction_index = *index;
          if (!notes.empty() && warnings && warned_meshes.insert(path).second) {
            std::string line = path + ": not mapped onto raystep's materials:";
            for (size_t k = 0; k < notes.size(); ++k) line += (k ? "; " : " ") + notes[k];
            warnings->push_back(line);
          }
          mesh = std::move(imported.mesh);
        }
      } catch (const InputError& e) {
        throw InputError(
            d.file, place + "/mesh/file", e.expected(),
            "'" + path + "'" + (e.place().empty() ? "" : " at " + e.place()) + ": " + e.found());
      } catch (const std::bad_alloc&) {
        throw InputError(d.file, place + "/mesh/file",
                         "a mesh that fits in memory (at most " +
                             std::to_string(limits::kMaxTriangles) + " triangles in the scene)",
                         "'" + path + "': out of memory while loading it");
      }
    } else if (const auto* s = std::get_if<Shape>(&od.geometry)) {
      mesh = make_shape_mesh(*s);
      if (const auto* p = std::get_if<PlaneShape>(s); p && !p->checker_material.empty()) {
        local.push_back(material_index.at(p->checker_material));
      }
    } else {
      const auto& in = std::get<InlineMesh>(od.geometry);
      for (const auto& name : in.triangle_materials) {
        if (local_of_name.emplace(name, uint32_t(local.size())).second) {
          local.push_back(material_index.at(name));
        }
      }
      mesh = inline_mesh(in, local_of_name, d.file, place);
    }
    if (static_cast<int64_t>(scene.triangles.size() + mesh.triangles.size()) >
        limits::kMaxTriangles) {
      throw InputError(d.file, place,
                       "a scene of at most " + std::to_string(limits::kMaxTriangles) + " triangles",
                       std::to_string(scene.triangles.size() + mesh.triangles.size()));
    }

    apply_transform(scene_move * transform_matrix(od.transform), mesh);
    check_world_extent(mesh, d.file, od.transform.empty() ? place : place + "/transform");
    if (!mesh.has_normals) compute_area_weighted_normals(mesh);
    if (od.smooth) {
      for (auto& m : local) m = variant(m, *od.smooth);
    }

    Object object;
    object.name = od.name.empty() ? "object " + std::to_string(i) : od.name;
    object.refraction_index = refraction_index;
    object.attenuation = od.attenuation;
    object.dispersion = od.dispersion ? make_dispersion(od) : no_dispersion(refraction_index);
    object.first_triangle = static_cast<uint32_t>(scene.triangles.size());
    const auto base = static_cast<uint32_t>(scene.vertices.size());
    // The first mesh's vertices are moved, not copied: a big mesh is not held twice.
    if (scene.vertices.empty())
      scene.vertices = std::move(mesh.vertices);
    else
      scene.vertices.insert(scene.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    std::vector<Vertex>().swap(mesh.vertices);
    if (!mesh.vertex_colors.empty()) {
      // The objects before this one, without colours, are white (shading/vertex_color.hpp).
      scene.vertex_colors.resize(base, VertexColor(1.0f));
      scene.vertex_colors.insert(scene.vertex_colors.end(), mesh.vertex_colors.begin(),
                                 mesh.vertex_colors.end());
    }
    if (scene.triangles.capacity() < scene.triangles.size() + mesh.triangles.size())
      scene.triangles.reserve(
          std::max(scene.triangles.size() + mesh.triangles.size(), 2 * scene.triangles.size()));
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const Vec3& a = scene.vertices[base + tri[0]].position;
      const Vec3& b = scene.vertices[base + tri[1]].position;
      const Vec3& c = scene.vertices[base + tri[2]].position;
      // Zero area: the cross product vanishes against the size of the triangle. Such a
      // triangle can never be hit (Nz = 0 for every ray) and has no normal: drop it.
      const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
      if (!(glm::length(glm::cross(b - a, c - a)) > 1e-12 * longest * longest)) {
        ++degenerate;
        continue;
      }
      Triangle out;
      out.v = {base + tri[0], base + tri[1], base + tri[2]};
      out.material = local[mesh.triangle_material.empty() ? 0 : mesh.triangle_material[t]];
      out.object = static_cast<uint32_t>(scene.objects.size());
      scene.triangles.push_back(out);
    }
    object.triangle_count = static_cast<uint32_t>(scene.triangles.size()) - object.first_triangle;
    scene.objects.push_back(object);
  }
  // And the objects after the last one with colours.
  if (!scene.vertex_colors.empty())
    scene.vertex_colors.resize(scene.vertices.size(), VertexColor(1.0f));
  if (degenerate > 0 && warnings) {
    warnings->push_back((d.file.empty() ? std::string("<scene>") : d.file) + ": dropped " +
                        std::to_string(degenerate) + " degenerate (zero-area) triangle" +
                        (degenerate == 1 ? "" : "s"));
  }
  if (scene.triangles.empty() && warnings) {
    warnings->push_back((d.file.empty() ? std::string("<scene>") : d.file) +
                        ": the scene has no triangles; the image will be the background");
  }
  return scene;
}

}  // namespace raystep
