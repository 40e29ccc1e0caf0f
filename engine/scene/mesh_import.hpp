#pragma once
// Meshes from files, through assimp: OBJ, PLY, OFF, 3DS, STL and every other format it reads.
// All meshes of the file are merged into one object; polygons are triangulated, and vertices
// that repeat (same position, normal and uv) are joined, so the mesh shares its corners.
#include <string>

#include "scene/mesh.hpp"

namespace raystep {

// Throws InputError naming the file when it cannot be read, holds no triangles, has more than
// `max_triangles`, or has a non-finite vertex.
Mesh import_mesh(const std::string& path, int64_t max_triangles);

}  // namespace raystep
