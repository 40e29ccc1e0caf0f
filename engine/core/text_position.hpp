#pragma once
// Where a byte of a text file is, as a person counts: "line 3, column 14" (both from 1).
// JSON parsers report byte offsets; error messages give lines and columns.
#include <string>

namespace raystep {

std::string line_and_column(const std::string& text, size_t byte);

}  // namespace raystep
