#pragma once
// A colour is three linear intensities (R, G, B). Scene files give material colours as
// numbers in [0,1] (the original stored bytes 0..255; divide by 255 to convert).
#include "core/vec.hpp"

namespace raystep {

using Color = glm::dvec3;

inline Color black() { return Color(0.0); }

}  // namespace raystep
