#include "core/number_words.hpp"

#include <cstdio>

namespace raystep {

std::string number_words(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

}  // namespace raystep
