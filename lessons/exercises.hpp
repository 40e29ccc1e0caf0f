#pragma once
// The functions the lessons' exercises ask a student to complete, one per lesson. Each lives
// in its lesson's folder (lessons/NN-name/exercise.cpp) and starts as a stub that returns
// std::nullopt; its check (ctest -R lesson_NN) skips until the stub is filled in, then
// compares the student's answer with the engine, which is the reference solution.
#include <optional>

#include "core/vec.hpp"
#include "scene/camera.hpp"

namespace raystep::lessons {

// Lesson 1: the unit direction of the primary ray through the centre of pixel (i, j).
std::optional<Vec3> primary_ray_direction(const Camera& camera, int i, int j);

// Lesson 2: does the +Z axis pass through the triangle a b c, given in the ray frame?
// (Steps 1 to 3 of the 2-D test, with the tie rule: an edge function of 0 counts as inside.)
std::optional<bool> origin_inside_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace raystep::lessons
