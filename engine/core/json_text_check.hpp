#pragma once
// Checks the text of a JSON file for what the JSON parser would accept silently, report at the
// wrong place, or choke on, before the parser sees it:
//   - text that is not UTF-8 (UTF-16 or UTF-32, with or without a byte-order mark);
//   - a NUL byte (the parser stops there and ignores the rest);
//   - nesting deeper than `max_depth` arrays and objects (everything that walks a parsed value
//     recursively, such as printing it into an error message, would overflow the stack);
//   - a member name given twice in one object (the parser keeps the last one, silently);
//   - a number too large for a double, such as 1e400, at its own line and column.
// One pass over the bytes, with no recursion, so any input is safe to check. Text that is not
// valid JSON for another reason passes, and the parser reports it.
#include <cstddef>
#include <cstdint>
#include <string>

namespace raystep {

// Throws InputError(file, "line L, column C (/json/pointer)", expected, found) at the first
// problem.
void check_json_text(const std::string& text, const std::string& file, int max_depth);

// Escapes a member name for a JSON pointer (RFC 6901: ~ -> ~0, / -> ~1).
std::string json_pointer_token(const std::string& key);

// The nesting depths the readers allow, far above what the writers make: a scene nests 6 deep
// (/objects/0/mesh/uvs/0 and its numbers), a ray tree 10 (it lists its rays flat, each with its
// parent's index, however deep the recursion went).
constexpr int kMaxSceneJsonDepth = 64;
constexpr int kMaxTreeJsonDepth = 64;
// The largest ray-tree file its readers take (a 64 x 64 region of the showcase is about
// 190 MB); scene files have theirs in scene/limits.hpp.
constexpr int64_t kMaxTreeFileBytes = int64_t{4} << 30;

}  // namespace raystep
