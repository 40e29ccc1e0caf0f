#pragma once
// PLY files read by raystep's own code, in this process, straight into a Mesh: ascii,
// binary_little_endian and binary_big_endian 1.0. Read from the "vertex" element: x y z, and
// when all of a group are there nx ny nz, a texture coordinate (u v, s t, texture_u texture_v
// or texture_s texture_t) and a colour (red green blue; integers are scaled by their type's
// largest value, so a uchar 255 is 1). From the "face" element: the list vertex_indices (or
// vertex_index) of any integer type; a polygon of n corners is fanned into n - 2 triangles
// around its first corner. Every other element and property is skipped, as its declared type
// says. The vertices are the file's own, in its order: shared corners stay shared.
//
// Why not assimp: it reads a 15 MB binary PLY of 832k triangles in some 5 s (with the sandbox's
// pipe); this reads it in a few hundredths, and a broken file is an error here, never a hang.
#include <cstdint>

#include "core/input_file.hpp"
#include "scene/mesh.hpp"

namespace raystep {

// Throws InputError naming the file, with the place "the header" (a header that is not PLY,
// counts beyond `max_triangles` or 3 x that many vertices, counts the file's size cannot hold),
// or the element and where it is: "vertex 12 (byte 4711)" in a binary file, "face 3 (line 20)"
// in an ascii one, elements numbered from 0 as the faces number them. Refused there: a file
// cut short, a word that is not a number of the property's type, a face of fewer than 3
// corners, a corner that is no vertex of the file, a position or normal that is not finite or
// beyond +-1e9, a texture coordinate beyond +-1e6, a colour outside [0, 1] (only read with
// `with_colors`). A file without triangles is refused too. Ctrl-C stops it.
Mesh read_ply(const InputFile& file, int64_t max_triangles, bool with_colors);

}  // namespace raystep
