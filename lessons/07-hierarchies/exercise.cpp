// Lesson 7 exercise: the bounding sphere of one triangle (SPEC 7, step 1).
//
// 1. The axis-aligned bounding box of the triangle: per axis, the smallest and the largest of
//    the three corners' coordinates (glm::min and glm::max work on whole vectors).
// 2. Its centre: halfway between the box's two extreme corners. (Not the mean of the three
//    corners! That point is inside the triangle too, but it is not the original's choice.)
// 3. The radius: the largest of the three distances from that centre to a corner
//    (glm::length of the difference).
//
// Then run:   ctest --test-dir build -R lesson_07
#include "lessons/07-hierarchies/exercise.hpp"

namespace raystep::lessons {

std::optional<BoundingSphere> triangle_sphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  (void)a;
  (void)b;
  (void)c;
  // Your code here.
  return std::nullopt;  // delete this line when your code returns the sphere
}

}  // namespace raystep::lessons
