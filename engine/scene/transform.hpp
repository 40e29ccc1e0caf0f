#pragma once
// Placing an object: the steps of its "transform" list, applied in the order written, as the
// original's scene moves were applied one after another (SPEC 8).
#include <glm/mat4x4.hpp>
#include <string>

#include "scene/description.hpp"
#include "scene/mesh.hpp"

namespace raystep {

glm::dmat4 transform_matrix(const Transform& steps);

// Moves positions by the matrix and normals by its inverse transpose (so that they stay
// perpendicular to the surface under non-uniform scaling), renormalised.
void apply_transform(const glm::dmat4& m, Mesh& mesh);
void apply_transform(const glm::dmat4& m, Light& light);

// The coordinate limit (limits::kMaxCoordinate) holds for what the tracer sees, not only for
// what the file says: five scale steps of 1e6, each allowed, would take a radius of 1e9 past
// the range of the accelerators' float boxes. Throws InputError at `place` (the object, or the
// light) with the first vertex outside.
void check_world_extent(const Mesh& mesh, const std::string& file, const std::string& place);
void check_world_extent(const Light& light, const std::string& file, const std::string& place);

}  // namespace raystep
