#pragma once
// What the ray-tree writer (ray_tree_json.hpp) and reader (tree_reader.hpp) agree on: the format
// version, the two encodings of the one schema (docs/ray-tree-format.md), and how much of the
// sphere tree a file carries.
#include <optional>
#include <string>
#include <string_view>

#include "core/named_values.hpp"

namespace raystep {

// Version 2 put the sphere tree after the pixels, with a "sphere_tree" member in the header
// saying how much of it the file holds; version 1 listed all of it before the pixels. The
// reader reads both.
constexpr int kRayTreeFormatVersion = 2;
constexpr int kOldestRayTreeFormatVersion = 1;

// The same document either as JSON text (readable, diffable) or as CBOR (RFC 8949: the same
// values in binary, several times smaller and faster to read). The writer picks by the output's
// extension; the reader by the file's first byte, whatever its name.
enum class TreeEncoding { json, cbor };

inline constexpr NameTable<TreeEncoding, 2> kTreeEncodingNames = {{
    {TreeEncoding::json, "json"},
    {TreeEncoding::cbor, "cbor"},
}};

// ".cbor" (any case) is CBOR; every other name is JSON.
TreeEncoding encoding_for_path(const std::string& path);

// The encoding of a file that begins with `first_byte`: a CBOR map starts with a byte from 0xA0
// to 0xBF, which no JSON text can start with (those are UTF-8 continuation bytes).
TreeEncoding encoding_of_content(unsigned char first_byte);

// Which spheres of the sphere tree a file lists (`raystep trace --sphere-tree`): those the
// recorded rays tested and their ancestors (the default), all of them, or none.
enum class SphereTreeContent { tested, all, none };

inline constexpr NameTable<SphereTreeContent, 3> kSphereTreeContentNames = {{
    {SphereTreeContent::tested, "tested"},
    {SphereTreeContent::all, "all"},
    {SphereTreeContent::none, "none"},
}};

}  // namespace raystep
