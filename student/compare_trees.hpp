#pragma once
// Where your ray tree first leaves the engine's (scripts/lesson.sh, step 4). Both files are ray
// trees of the same pixel (docs/ray-tree-format.md). The rays are compared in the order of their
// ids -- the order the tracer made them, depth first -- and each ray's fields in the order the
// file lists them (kind, origin, direction, frame, hit, surface, secondary, lights, colour):
// the first field that differs is where your code first did something else, and everything
// after it may differ only because of it.
#include <optional>
#include <string>

namespace raystep::student {

struct TreeParting {
  std::string where;  // "ray 3 (refracted), direction"
  std::string yours, engine;
  int ray = -1;  // the ray's id, -1 when the pixels' values alone differ
};

// Nothing when the trees agree (numbers to a relative 1e-7). Throws InputError for a file that
// is not a ray tree.
std::optional<TreeParting> first_parting(const std::string& yours_path,
                                         const std::string& engine_path);

}  // namespace raystep::student
