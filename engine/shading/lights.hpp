#pragma once
// Lesson 5: how much of a light reaches a point before shadows are considered (SPEC 1).
// Omni lights shine everywhere; spots only inside their cone of half-angle Lim about Dir,
//   spot:          1 inside the cone (angle <= Lim), 0 outside: a hard edge;
//   spot_falloff:  1 - angle / Lim inside the cone: full on the axis, 0 at the edge.
// There is no fall-off with distance, as in the original: intensities are used as given.
#include "scene/light.hpp"

namespace raystep {

double spot_factor(const Light& light, const Vec3& point);

}  // namespace raystep
