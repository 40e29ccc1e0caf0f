// Lesson 3 exercise: the mirror direction, in the ray's own frame.
//
// In the frame of the incident ray, the ray runs along +Z: its direction is I = (0, 0, 1).
// n is the unit normal of the surface it hit, also given in that frame; it may point either way
// (towards the ray or away from it). Return the unit direction of the reflected ray, in the
// same frame, from R = I - 2 (N.I) N -- and with I = (0, 0, 1), N.I is simply n.z.
//
// Then run:   ctest --test-dir build -R lesson_03
// Until you do, the check is skipped. Hint: the answer must not change if n is replaced by -n.
#include "lessons/exercises.hpp"

namespace raystep::lessons {

std::optional<Vec3> reflected_direction_in_frame(const Vec3& n) {
  (void)n;
  // Your code here: three components, six multiplications, no dot product needed.
  return std::nullopt;  // delete this line when your code returns the direction
}

}  // namespace raystep::lessons
