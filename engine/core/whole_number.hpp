#pragma once
// A whole number read from the command line exactly as written, or nothing. Read into 64 bits
// and range-checked by the caller: read into an int (sscanf's %d), 4294967297 wrapped around
// to 1 and traced a pixel nobody asked for.
#include <cstdint>
#include <optional>
#include <string_view>

namespace raystep {

// Spaces around the number are allowed; anything else (a sign of its own, a fraction, a unit,
// a number beyond 64 bits) gives nothing.
std::optional<int64_t> parse_whole_number(std::string_view text);

}  // namespace raystep
