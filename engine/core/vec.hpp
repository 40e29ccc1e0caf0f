#pragma once
// The engine's vector types. Geometry is computed in double precision, as the original
// Delphi program did with its `real` type: the teaching path favours clarity over speed.
// The accelerators keep their own compact float copies where speed matters (accel/).
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace raystep {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;

}  // namespace raystep
