#pragma once
// A mesh file is checked by our own code before the importer runs: it reads the counts the
// file announces (a PLY or OFF header, a binary STL's triangle count) or counts the faces
// itself (an OBJ's `f` lines, an ASCII STL's facets), so that a file above the triangle
// limit is refused at once, before assimp has allocated gigabytes for it. An OBJ's numbers
// are checked on the way, with their line: finite, and within the limits of a scene file.
#include <cstdint>

#include "core/input_file.hpp"

namespace raystep {

// Throws InputError naming the file and the place ("the header", "line 40") when the file
// announces or holds more than `max_triangles` triangles, more than 3 x max_triangles
// vertices, or, in an OBJ, a position, normal or texture coordinate that is not finite or is
// out of range. Formats it does not know pass unchecked (the count is checked after import).
void check_mesh_file(const InputFile& file, int64_t max_triangles);

}  // namespace raystep
