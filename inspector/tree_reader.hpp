#pragma once
// Reading a ray-tree file, format version 1 (docs/ray-tree.schema.json). Every wrong value is
// an InputError naming the file and the JSON pointer of the value at fault (or the line and
// column of a syntax error), what was expected and what was found.
#include <string>

#include "tree_model.hpp"

namespace raystep::inspect {

constexpr int kTreeFormatVersion = 1;

// Reads and checks the file's own consistency: ids are indices, parents, children and
// feelers name rays of the same sample, lights, objects, materials and spheres name entries
// of the header. Whether the triangles exist is checked against the scene (scene_link.hpp).
TreeFile read_tree_file(const std::string& path);

// The same from text; `file` is used in messages.
TreeFile parse_tree(const std::string& text, const std::string& file);

}  // namespace raystep::inspect
