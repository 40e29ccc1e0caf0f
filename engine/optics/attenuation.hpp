#pragma once
// Lesson 4: absorption inside a medium (SPEC 4). Light that travels a distance d through an
// object of attenuation coefficient delta keeps the share exp(-delta d) (the Beer-Lambert law):
// 1 in air (delta = 0), falling by a factor e every 1/delta world units.
#include <cmath>

namespace raystep {

inline double medium_attenuation(double delta, double distance) {
  return std::exp(-delta * distance);
}

}  // namespace raystep
