#pragma once
// Lesson 1: the ray-triangle test in world space (Moller and Trumbore, 1997). The ray is
// origin + t dir; the point is A + u (B - A) + v (C - A); solving by Cramer's rule gives t, u, v.
// It is the usual textbook test. It is not watertight: at an edge shared by two triangles,
// rounding may put the point outside both, so a ray can slip through a closed mesh (lesson 2
// shows the test in the ray frame, which cannot).
#include "core/ray.hpp"
#include "geometry/triangle_hit.hpp"

namespace raystep {

std::optional<TriangleHit> intersect_triangle_world(const Ray& ray, const Vec3& a, const Vec3& b,
                                                    const Vec3& c);

}  // namespace raystep
