#pragma once
// Meshes from files, through assimp: OBJ, PLY, OFF, 3DS, STL and every other format it reads.
// All meshes of the file are merged into one object; polygons are triangulated, and vertices
// that repeat (same position, normal and uv) are joined, so the mesh shares its corners.
#include <string>

#include "scene/mesh.hpp"

namespace raystep {

// Throws InputError naming the file when it cannot be read, holds no triangles, has more than
// `max_triangles`, or has a non-finite vertex.
//
// assimp is run in a child process (scene/sandbox.hpp): on some broken files it loops forever
// or aborts on an internal assertion (a truncated PLY header, an OFF file whose counts lie),
// and a teaching tool must answer a broken file with a message, not a hang or a crash.
Mesh import_mesh(const std::string& path, int64_t max_triangles, int timeout_seconds = 60);

// The same in this process, with no protection: for tests of the import itself.
Mesh import_mesh_in_process(const std::string& path, int64_t max_triangles);

}  // namespace raystep
