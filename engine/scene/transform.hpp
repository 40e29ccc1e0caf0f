#pragma once
// Placing an object: the steps of its "transform" list, applied in the order written, as the
// original's scene moves were applied one after another (SPEC 8).
#include <glm/mat4x4.hpp>

#include "scene/description.hpp"
#include "scene/mesh.hpp"

namespace raystep {

glm::dmat4 transform_matrix(const Transform& steps);

// Moves positions by the matrix and normals by its inverse transpose (so that they stay
// perpendicular to the surface under non-uniform scaling), renormalised.
void apply_transform(const glm::dmat4& m, Mesh& mesh);
void apply_transform(const glm::dmat4& m, Light& light);

}  // namespace raystep
