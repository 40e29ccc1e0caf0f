#pragma once
// A number as a message shows it: up to six significant digits, no trailing zeros ("%g"), so
// that 0.2 reads 0.2 and not 0.20000000000000001.
#include <string>

namespace raystep {

std::string number_words(double x);

}  // namespace raystep
