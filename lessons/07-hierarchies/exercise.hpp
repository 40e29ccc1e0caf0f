#pragma once
// Lesson 7's exercise (lessons/07-hierarchies/README.md, section 6): step 1 of building the
// hierarchy of bounding spheres (SPEC 7). Complete exercise.cpp beside this file, then run
//   ctest --test-dir build -R lesson_07
// The check compares your answer with the engine's (accel/sphere_tree.hpp).
#include <optional>

#include "accel/sphere_tree.hpp"

namespace raystep::lessons {

// The bounding sphere of the triangle a b c as the original builds it: centred on the centre
// of the triangle's axis-aligned bounding box, with the largest distance from that centre to
// a corner as its radius. Return std::nullopt until you have written it.
std::optional<BoundingSphere> triangle_sphere(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace raystep::lessons
