#pragma once
// Lesson 5: the normal used for shading. For a triangle marked smooth (Phong shading), the
// vertex normals are interpolated over the triangle with the hit's barycentric coordinates,
//   N = normalise((1 - u - v) N_A + u N_B + v N_C),
// which is the affine map the original solves from the triangle's frame coordinates,
// evaluated at x = y = 0. Flat triangles use the face normal. Before stage shading every
// triangle is flat: lesson 5 is where the facets of a sphere melt away.
#include "scene/scene.hpp"

namespace raystep {

// The blend itself, for the normals at the corners A, B and C: unit length, or 0 when the
// weighted sum is 0 (opposite corner normals), where the caller uses the face normal.
Vec3 interpolate_normal(const Vec3& na, const Vec3& nb, const Vec3& nc, double u, double v);
// Texture coordinates are blended the same way, and not normalised.
Vec2 interpolate_uv(const Vec2& ta, const Vec2& tb, const Vec2& tc, double u, double v);

// The same for a triangle of the scene (through the plug-in points).
Vec3 interpolated_normal(const Scene& scene, uint32_t triangle, double u, double v);
Vec2 interpolated_uv(const Scene& scene, uint32_t triangle, double u, double v);

}  // namespace raystep
