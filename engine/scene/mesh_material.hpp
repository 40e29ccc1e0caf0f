#pragma once
// The materials that come with a mesh file (an OBJ's MTL, a glTF's materials, a PLY's vertex
// colours), mapped onto raystep's (docs/scene-format.md, "Materials from the mesh file").
//
// The importer (scene/mesh_import.cpp) reads what the file says into a FileMaterial, in the
// file's own terms; map_file_material turns that into raystep's coefficients. The mapping is
// here, apart from assimp, so that it can be read, and tested, on its own.
#include <optional>
#include <string>
#include <vector>

#include "core/color.hpp"
#include "scene/material.hpp"
#include "scene/mesh.hpp"

namespace raystep {

// What a mesh file says about one surface, in its own terms (the MTL and glTF names in the
// comments). An empty optional: the file does not say.
struct FileMaterial {
  std::string name;
  bool given = true;                   // false: the file has none (assimp made one up)
  std::optional<Color> diffuse;        // Kd; glTF baseColorFactor
  std::optional<Color> specular;       // Ks
  std::optional<double> shininess;     // Ns, the Phong exponent
  std::optional<double> opacity;       // d, or 1 - Tr; glTF baseColorFactor's alpha ("BLEND")
  std::optional<double> transmission;  // glTF KHR_materials_transmission
  std::optional<double> ior;           // Ni; glTF KHR_materials_ior
  std::string texture;                 // map_Kd; glTF baseColorTexture ("" none)
  int embedded_texture = -1;           // the texture is inside the file: ImportedMesh::textures
};

// A mesh file's material as raystep uses it.
struct MeshMaterial {
  Material material;          // its texture is still -1: build_scene loads the image
  std::string texture;        // as the file names it, relative to the file's folder; "" none
  int embedded_texture = -1;  // or an index into ImportedMesh::textures
  std::optional<double> refraction_index;  // the file's IOR, for a material that lets light through
};

// A texture stored inside the mesh file (a .glb's, a glTF data URI's): the image file's bytes,
// PNG or JPEG, decoded by the scene builder like any texture file.
struct EmbeddedTexture {
  std::string format_hint;  // assimp's, such as "png" or "jpg"; may be empty
  std::vector<unsigned char> bytes;
};

// A mesh file as imported: its geometry, and, when asked for, what it says about its surfaces.
struct ImportedMesh {
  Mesh mesh;  // triangle_material indexes `materials`; vertex_colors are the file's, if any
  std::vector<MeshMaterial> materials;
  std::vector<EmbeddedTexture> textures;
  std::vector<std::string> unmapped;  // what the file has and raystep cannot show, each once
};

// As many materials as a scene file may name (scene_json.cpp): a mesh file with more is refused.
constexpr size_t kMaxFileMaterials = 100000;

// raystep's ambient share before the split below: files seldom give a meaningful ambient
// colour (Blender writes Ka 1 1 1), so the default material's 0.1 stands in for it.
constexpr double kMeshAmbientWeight = 0.1;

// The mapping (docs/scene-format.md has the table):
//   C      = the diffuse colour (raystep's default 0.8 when the file gives none); white for a
//            made-up material on a mesh with vertex colours, so that they are the colour
//   t      = the share passed on: 1 - opacity, or the transmission if larger
//   ka, kd, ks = (1 - t) x (0.1, 1, mean of Ks) / (0.1 + 1 + mean of Ks): the file's diffuse
//            and specular strengths in proportion, the local terms taking what t leaves, so
//            that Part = 1 - ka - kd - ks = t (the refraction model)
//   kt = t, kr = 0 (the simple model); phong = Ns (20 when not given)
//   refraction_index = the IOR, when t > 0
// A made-up material (`given` false) is raystep's default material. Throws InputError naming
// `path` and `place` (file_material_place) when a value is outside its range (colours and
// shares in [0, 1], shininess in [0, 10000], all finite). An IOR outside (0, 1e6] (MTL files
// often say "Ni 0") is not used; `notes` receives that, and what else was approximated.
MeshMaterial map_file_material(const FileMaterial& file, bool vertex_colors,
                               const std::string& path, const std::string& place,
                               std::vector<std::string>* notes = nullptr);

// "material 'NAME'" (or "material N" when it has no name): the place in messages.
std::string file_material_place(const std::string& name, size_t index);

}  // namespace raystep
