#pragma once
// "Did you mean ...?" for a mistyped name: the scene reader's light types, the command line's
// options and the values of its enum-like options. One rule everywhere, so that a typo is
// caught the same way in a file and on the command line.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace raystep {

// The number of single-character insertions, deletions, substitutions and swaps of two
// neighbours that turn `a` into `b` (optimal string alignment distance), ignoring ASCII case:
// "shadws" is 1 from "shadows", "sahdows" 1 too (a swap), "Omni" 0 from "omni".
size_t edit_distance(std::string_view a, std::string_view b);

// The candidate `word` was most likely meant to be, or nothing when none is close: a
// candidate `word` starts (at least 3 characters, and only one candidate so), else the nearest
// within a distance that grows with the word's length (1 up to 4 characters, 2 up to 8, then
// 3), the first in `candidates` on a tie. `word` itself, if a candidate, is not suggested.
std::optional<std::string> did_you_mean(std::string_view word,
                                        const std::vector<std::string>& candidates);

}  // namespace raystep
