#include "scene/mesh_import.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "scene/limits.hpp"
#include "scene/mesh_file_check.hpp"
#include "scene/obj_reader.hpp"
#include "scene/ply_reader.hpp"
#include "scene/sandbox.hpp"

namespace raystep {

namespace {

namespace fs = std::filesystem;

// The program that runs assimp (mesh_importer/main.cpp), found in this order: the file
// RAYSTEP_MESH_IMPORTER names; beside the running program (build/bin, or an installation's
// bin); the bin folder of the installation the engine was built for; PATH.
std::string importer_program() {
  constexpr const char* kProgram = "raystep-mesh-import";
  if (const char* named = std::getenv("RAYSTEP_MESH_IMPORTER"); named && *named) return named;
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path beside = program.parent_path() / kProgram;
    if (fs::exists(beside, error)) return beside.string();
  }
#ifdef RAYSTEP_INSTALL_BINDIR
  const fs::path installed = fs::path(RAYSTEP_INSTALL_BINDIR) / kProgram;
  if (fs::exists(installed, error)) return installed.string();
#endif
  return kProgram;
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

// ---- raystep's own readers: PLY, and OBJ when its materials are not wanted -----------------

// Whether raystep's own reader reads this file: a .ply always (it has no materials, only
// vertex colours, which the reader reads), a .obj when only its geometry is wanted (its MTL
// materials, textures and vertex colours are assimp's to read).
bool own_reader_reads(const std::string& path, MeshSurfaces surfaces) {
  const std::string ext = lower_extension(path);
  return ext == ".ply" || (ext == ".obj" && surfaces == MeshSurfaces::ignored);
}

ImportedMesh read_with_own_reader(const InputFile& file, int64_t max_triangles,
                                  MeshSurfaces surfaces) {
  ImportedMesh imported;
  const bool with_surfaces = surfaces == MeshSurfaces::imported;
  if (lower_extension(file.path()) == ".ply") {
    imported.mesh = read_ply(file, max_triangles, with_surfaces);
    if (with_surfaces) {
      // A PLY says nothing of its surfaces: raystep's default material, white under colours,
      // without a name, as assimp gives it.
      FileMaterial none;
      none.given = false;
      imported.materials.push_back(map_file_material(none, !imported.mesh.vertex_colors.empty(),
                                                     file.path(), file_material_place(none.name, 0),
                                                     &imported.unmapped));
    }
  } else {
    imported.mesh = read_obj(file, max_triangles);
  }
  // As assimp's path does: corners equal in every value are one vertex, normals are unit.
  join_identical_vertices(imported.mesh);
  normalise_file_normals(imported.mesh);
  return imported;
}

ImportedMesh import_mesh(const std::string& path, int64_t max_triangles, int timeout_seconds,
                         MeshSurfaces surfaces) {
  const InputFile file(path, "a mesh file", limits::kMaxMeshFileBytes);
  // Our own readers check every byte they read and run here, with no copy of the mesh.
  if (own_reader_reads(path, surfaces)) return read_with_own_reader(file, max_triangles, surfaces);
  // Opened and checked here, by our own code, before the importer runs in its sandbox.
  check_mesh_file(file, max_triangles);
  // assimp reads a big OBJ at some 15 MB/s (measured: 20 M triangles, 650 MB, 45 s on a busy
  // machine), so the time allowed grows with the file: an importer is taken for hung only
  // when it is slower than 4 MiB a second. Ctrl-C stops it at any time.
  const int64_t allowed = timeout_seconds + file.size() / (int64_t{4} << 20);
  const std::vector<std::string> arguments = {
      path, std::to_string(max_triangles),
      surfaces == MeshSurfaces::imported ? "imported" : "ignored"};
  return run_program_sandboxed(path, importer_program(), arguments,
                               static_cast<int>(std::min<int64_t>(allowed, INT32_MAX)));
}

}  // namespace raystep
