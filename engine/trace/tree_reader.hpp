#pragma once
// Reading a ray-tree file (docs/ray-tree-format.md, docs/ray-tree.schema.json), JSON or CBOR,
// format version 1 or 2. Every wrong value is an InputError naming the file and the JSON pointer
// of the value at fault (or the line and column of a JSON syntax error, the byte of a CBOR one),
// what was expected and what was found. The file is read as it is parsed, one pixel at a time,
// so memory holds the model, not the parsed document.
#include <string>

#include "trace/tree_file.hpp"

namespace raystep {

// Reads and checks the file's own consistency: ids are indices, parents, children and
// feelers name rays of the same sample, lights, objects, materials and spheres name entries
// of the header. Whether the triangles exist is checked against the scene (the inspector's
// load_scene_for). The encoding is told by the content, not the name.
TreeFile read_tree_file(const std::string& path);

// The same from the file's bytes (JSON text or CBOR); `file` is used in messages.
TreeFile parse_tree(const std::string& bytes, const std::string& file);

}  // namespace raystep
