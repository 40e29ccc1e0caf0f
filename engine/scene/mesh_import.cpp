#include "scene/mesh_import.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "scene/limits.hpp"
#include "scene/sandbox.hpp"

namespace raystep {

Mesh import_mesh_in_process(const std::string& path, int64_t max_triangles) {
  Assimp::Importer importer;
  // Lines and points are dropped; a mesh is triangles only.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                aiProcess_PreTransformVertices);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw InputError(path, "", "a mesh assimp can read (OBJ, PLY, OFF, 3DS, STL, ...)",
                     importer.GetErrorString());
  }

  Mesh mesh;
  int64_t triangles = 0;
  bool all_have_normals = true;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    triangles += scene->mMeshes[i]->mNumFaces;
    all_have_normals = all_have_normals && scene->mMeshes[i]->HasNormals();
  }
  if (triangles == 0) throw InputError(path, "", "a mesh with triangles", "none");
  if (triangles > max_triangles) {
    throw InputError(path, "", "at most " + std::to_string(max_triangles) + " triangles",
                     std::to_string(triangles));
  }

  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      Vertex vertex;
      const aiVector3D& p = m->mVertices[v];
      vertex.position = {p.x, p.y, p.z};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw InputError(path, "vertex " + std::to_string(mesh.vertices.size() + 1),
                         "finite coordinates", "a non-finite number");
      }
      if (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) > limits::kMaxCoordinate) {
        throw InputError(path, "vertex " + std::to_string(mesh.vertices.size() + 1),
                         "coordinates within +-1e9", std::to_string(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)})));
      }
      if (all_have_normals) vertex.normal = {m->mNormals[v].x, m->mNormals[v].y, m->mNormals[v].z};
      if (m->HasTextureCoords(0)) vertex.uv = {m->mTextureCoords[0][v].x, m->mTextureCoords[0][v].y};
      mesh.vertices.push_back(vertex);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  if (mesh.triangles.empty()) throw InputError(path, "", "a mesh with triangles", "none");
  mesh.has_normals = all_have_normals;
  if (mesh.has_normals) {
    // A file's normals may be of any length, or zero; keep only usable ones.
    bool usable = true;
    for (auto& v : mesh.vertices) {
      const double len = glm::length(v.normal);
      if (!(len > 0.0) || !std::isfinite(len)) usable = false;
      else v.normal /= len;
    }
    mesh.has_normals = usable;
  }
  return mesh;
}

namespace {
// assimp's PLY reader never returns on a header that is cut off before "end_header" (found by
// tests/bad-inputs): check for it here, at once, instead of waiting for the sandbox's timeout.
void check_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.rfind("ply", 0) == 0 && head.find("end_header") == std::string::npos) {
    throw InputError(path, "the header", "a PLY header that ends with \"end_header\"",
                     "none in the first " + std::to_string(head.size()) + " bytes");
  }
}
}  // namespace

Mesh import_mesh(const std::string& path, int64_t max_triangles, int timeout_seconds) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "a mesh file", "a directory");
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "a mesh file", "no such file");
  check_ply_header(path);
  return run_sandboxed(path, [&] { return import_mesh_in_process(path, max_triangles); }, timeout_seconds);
}

}  // namespace raystep
