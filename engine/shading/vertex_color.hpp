#pragma once
// Colours given per vertex by a mesh file (a PLY's, a glTF's COLOR_0), beyond the coursework:
// blended over the triangle with the hit's barycentric coordinates, as the normals are,
//   K = (1 - u - v) K_A + u K_B + v K_C,
// and multiplied into the surface colour C (the material's colour or its texel) at every stage.
#include "scene/scene.hpp"

namespace raystep {

// White when the scene has no vertex colours, so that C is unchanged.
Color interpolated_vertex_color(const Scene& scene, uint32_t triangle, double u, double v);

}  // namespace raystep
