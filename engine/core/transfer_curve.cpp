#include "core/transfer_curve.hpp"

#include <algorithm>
#include <cmath>

namespace raystep {

// The constants of IEC 61966-2-1. The line (slope 12.92) and the offset power curve meet at
// light 0.0031308, code 0.04045, where both have nearly the same slope.
double srgb_encode(double light) {
  light = std::clamp(light, 0.0, 1.0);
  if (light <= 0.0031308) return 12.92 * light;
  return 1.055 * std::pow(light, 1.0 / 2.4) - 0.055;
}

double srgb_decode(double code) {
  code = std::clamp(code, 0.0, 1.0);
  if (code <= 0.04045) return code / 12.92;
  return std::pow((code + 0.055) / 1.055, 2.4);
}

}  // namespace raystep
