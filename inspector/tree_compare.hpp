#pragma once
// Two ray trees of the same pixel, side by side: the engine's (the tree shown) and a second one,
// usually the student's (`raystep-inspect ENGINE.json --compare YOURS.json`, docs/inspector.md).
// This finds the second tree's pixel and the first ray where the two trees part, field by field,
// in the order the tracer fills a ray in. Plain data: no VTK here (compare_layer.hpp draws it).
#include <optional>
#include <string>
#include <vector>

#include "trace/tree_file.hpp"

namespace raystep::inspect {

// The first recorded field where ray `ray` of the second tree leaves the same ray of the first.
struct RayDifference {
  NodeRef ray;
  std::string field;          // e.g. "direction", "secondary kr", "light 0 diffuse"
  std::string first, second;  // the two values, to 6 significant digits
};

// What the trees have in common and where they part. `first` is set only when a ray index exists
// in both trees and differs; `note` says what else differs (ray or sample counts), or "".
// `traversal` is set only when no ray's physics differs but the work that found the hits does
// (spheres or triangles tested): the same trees reached by another accelerator or sphere order.
struct TreeDifference {
  std::optional<RayDifference> first;
  std::optional<RayDifference> traversal;
  std::string note;
  bool same() const { return !first && note.empty(); }
};

TreeDifference compare_pixels(const PixelTree& first, const PixelTree& second);

// For a person, indented lines: "first differing ray 2 (sample 0): direction", then the value of
// each tree ("yours (...)", "the engine's (...)"), then the note, then a traversal difference.
// `label` names the second tree, `first_label` the first (--compare-label, --label).
std::string describe_difference(const TreeDifference& d, const std::string& label,
                                const std::string& first_label = "the engine's");

// The options the two trees were traced with that differ, one "transparency: simple against
// refraction" line each (the second tree's value first), so a comparison of two options says
// which two it compares.
std::vector<std::string> option_differences(const TreeFile& first, const TreeFile& second);

// The second tree, read and matched to the first: same scene (checked against the scene by the
// caller), same image size, and the pixel the first tree shows.
struct Comparison {
  std::string label = "yours";               // --compare-label: the second tree
  std::string first_label = "the engine's";  // --label: the first tree
  TreeFile tree;
  int pixel_index = 0;  // the pixel of `tree` at the first tree's shown pixel
  int x = 0, y = 0;     // that pixel
  TreeDifference difference;
  std::vector<std::string> options;  // option_differences(first, tree)
  const PixelTree& pixel() const { return tree.pixels[pixel_index]; }
};

// Matches `second` to the pixel `shown` of `first`. Throws InputError naming the second file and
// the JSON pointer when its image size differs or it holds no pixel at shown's x,y.
Comparison match_comparison(const TreeFile& first, const PixelTree& shown, TreeFile second,
                            const std::string& label);

}  // namespace raystep::inspect
