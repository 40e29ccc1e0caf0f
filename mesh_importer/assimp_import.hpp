#pragma once
// Mesh files through assimp, in this process (scene/mesh_import.hpp says which files go to
// assimp and why it runs in a child). Linked into raystep-mesh-import, the child, and into the
// tests and the fuzzers, never into the programs a user runs.
#include <cstdint>
#include <string>

#include "core/input_file.hpp"
#include "scene/mesh_import.hpp"

namespace raystep {

// An already opened and checked file (check_mesh_file) through assimp: the geometry, and with
// MeshSurfaces::imported its materials. Throws InputError naming the file.
ImportedMesh import_opened_mesh(const InputFile& file, int64_t max_triangles,
                                MeshSurfaces surfaces);

// import_mesh in this process, with no protection: for tests of the import itself.
ImportedMesh import_mesh_in_process(const std::string& path, int64_t max_triangles,
                                    MeshSurfaces surfaces = MeshSurfaces::ignored);

// Through assimp, in this process, whatever the format: for tests that compare our own readers
// with it.
ImportedMesh import_mesh_with_assimp(const std::string& path, int64_t max_triangles,
                                     MeshSurfaces surfaces = MeshSurfaces::ignored);

}  // namespace raystep
