#pragma once
// OBJ files read by raystep's own code, in this process, straight into a Mesh: v (x y z; a
// w or a colour after them is not read), vt (u, and v or 0), vn, and f with its corners in
// every form: v, v/vt, v//vn, v/vt/vn, each index from 1 or, negative, counted back from the
// last one read (-1 is the latest). A polygon of n corners is fanned into n - 2 triangles
// around its first corner. o, g, s, usemtl, mtllib, l, p and comments are not read: the mesh
// is one object, and its materials are the scene's (an OBJ whose materials are imported goes
// through assimp instead, scene/mesh_import.hpp).
//
// Corners that name the same (v, vt, vn) are one vertex. A file without vt and vn lines, the
// common case of a big scanned mesh, needs no such table: its vertex k is its position k, read
// straight into the mesh.
#include <cstdint>

#include "core/input_file.hpp"
#include "scene/mesh.hpp"

namespace raystep {

// Throws InputError naming the file and "line N": a number that is not one, not finite or
// beyond the limits of a scene file (positions and normals +-1e9, texture coordinates +-1e6),
// a face of fewer than 3 corners, an index that is 0 or names nothing read so far, a corner
// form that is not one of the four, more than `max_triangles` triangles (or 3 x that many
// positions); a file without triangles. Ctrl-C stops it.
Mesh read_obj(const InputFile& file, int64_t max_triangles);

}  // namespace raystep
