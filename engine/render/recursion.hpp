#pragma once
// Lesson 3: the two rules that make the Ray procedure a recursion (SPEC 2).
//
// A secondary ray's frame is built in its parent's frame, where the parent is the +Z axis and the
// hit is (0, 0, t): L(i+1) = the frame at the new origin along the new direction, both given in
// the parent's frame, and M(i+1) = L(i+1) M(i). Nothing is inverted, ever.
//
// The depth limit: a ray of generation `depth` or more is not traced; it returns the ambient
// light Ia, the original's "average brightness". Primary rays are generation 0, so --depth 1
// gives primary rays only.
#include "core/frame.hpp"

namespace raystep {

Frame child_frame(const Frame& parent, const Vec3& origin_in_frame, const Vec3& direction_in_frame);

inline bool beyond_depth_limit(int generation, int depth) { return generation >= depth; }

}  // namespace raystep
