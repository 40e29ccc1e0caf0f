#pragma once
// Lesson 2: the ray-triangle test in the ray's own frame (SPEC section 3, steps 1-5).
//
// In the frame M the ray is the +Z axis, x = y = 0, z > 0. So the test is two-dimensional:
//
//          y                     The triangle A'B'C' is the triangle's image under M,
//          |    B'               projected on the XY plane. The ray hits it when the
//          |   /  \              origin O = (0, 0) is inside A'B'C', i.e. on the same side
//     -----O--/----\---- x       of all three edges:
//          | A'-----C'              e_AB = A'x B'y - A'y B'x    (twice the signed area of O A' B')
//                                   e_BC = B'x C'y - B'y C'x
//                                   e_CA = C'x A'y - C'y A'x
// all three >= 0, or all three <= 0. Their sum is N'z, the z of the face normal
// (B' - A') x (C' - A'); the hit distance comes from the plane N'.(P - A') = 0 at x = y = 0:
// z = (N'.A') / N'z.
//
// The tie rule (why no ray slips through a closed mesh): an edge function that is exactly 0
// counts as inside for both signs. Two triangles sharing the edge PQ compute e_PQ and e_QP from
// the same transformed vertices; in floating point a*b - c*d and c*d - a*b are exact negatives,
// so the two triangles always see opposite signs or both see 0: a ray through the edge is
// inside at least one of them. Steps 1-2 (quick rejection) only reject when all three x (or y)
// are strictly on one side of 0, so they never reject a ray through an edge either.
#include "core/frame.hpp"
#include "geometry/triangle_hit.hpp"

namespace raystep {

// a, b, c in world space; the frame maps them to the ray's system.
std::optional<TriangleHit> intersect_triangle_frame(const Frame& frame, const Vec3& a,
                                                    const Vec3& b, const Vec3& c);

// The same test for vertices already in the ray frame (how the steps are shown in lesson 2).
std::optional<TriangleHit> intersect_triangle_in_frame(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace raystep
