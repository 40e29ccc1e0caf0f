// Lesson 2 exercise: the 2-D heart of the triangle test in the ray frame.
//
// a, b, c are the triangle's vertices already transformed into the ray's frame, where the ray
// is the +Z axis. Return whether the origin (0, 0) of the XY plane lies inside the triangle's
// projection: compute the three edge functions
//     e_ab = a.x * b.y - a.y * b.x,   e_bc = ...,   e_ca = ...
// and answer true when all three are >= 0 or all three are <= 0 (the tie rule: 0 counts as
// inside, so that no ray slips between two triangles sharing an edge).
//
// Then run:   ctest --test-dir build -R lesson_02
#include "lessons/exercises.hpp"

namespace raystep::lessons {

std::optional<bool> origin_inside_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  (void)a;
  (void)b;
  (void)c;
  // Your code here.
  return std::nullopt;  // delete this line when your code returns the answer
}

}  // namespace raystep::lessons
