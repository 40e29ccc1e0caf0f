#pragma once
#include "core/vec.hpp"

namespace raystep {

// A ray in world space: the points origin + t * direction for t > 0. The direction is kept
// unit length so that t is a distance (needed by the attenuation exp(-delta * d), SPEC 4).
struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 0.0, 1.0};

  Vec3 at(double t) const { return origin + t * direction; }
};

}  // namespace raystep
