#pragma once
// The functions the lessons' exercises ask a student to complete, one per lesson. Each lives
// in its lesson's folder (lessons/NN-name/exercise.cpp) and starts as a stub that returns
// std::nullopt; its check (ctest -R lesson_NN) skips until the stub is filled in, then
// compares the student's answer with the engine, which is the reference solution.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/color.hpp"
#include "core/vec.hpp"
#include "optics/transparency.hpp"
#include "scene/camera.hpp"
#include "scene/material.hpp"
#include "scene/scene.hpp"

namespace raystep::lessons {

// Lesson 1: the unit direction of the primary ray through the centre of pixel (i, j).
std::optional<Vec3> primary_ray_direction(const Camera& camera, int i, int j);

// Lesson 2: does the +Z axis pass through the triangle a b c, given in the ray frame?
// (Steps 1 to 3 of the 2-D test, with the tie rule: an edge function of 0 counts as inside.)
std::optional<bool> origin_inside_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

// Lesson 3: the mirror direction, in the incident ray's own frame (where the incident direction
// is +Z), of a ray meeting a surface of unit normal n (given in that frame, either orientation).
std::optional<Vec3> reflected_direction_in_frame(const Vec3& n);

// Lesson 4: the Fresnel reflectance F for unpolarised light going from index n1 into index n2
// at an angle of incidence whose cosine is cos1 (in (0, 1]); 1 on total internal reflection.
std::optional<double> fresnel_reflectance(double n1, double n2, double cos1);

// Lesson 5: the diffuse plus specular light of ONE light at a surface point (SPEC 5):
// Kd C Ij (N.L) + Ks Ij cos^p(alpha). n: unit shading normal facing the viewer; mirror: unit
// mirror direction of the view ray; to_light: unit direction to the light; arriving: Ij.
std::optional<Color> diffuse_plus_specular(const Material& m, const Color& c, const Vec3& n,
                                           const Vec3& mirror, const Vec3& to_light,
                                           const Color& arriving);

// Lesson 6: the share of a light that a shadow feeler along `direction` (unit, world) lets
// through, having crossed the triangles `blockers` of `scene` on its way to the light.
std::optional<double> feeler_transmittance(const Scene& scene, TransparencyModel model,
                                           const std::vector<uint32_t>& blockers,
                                           const Vec3& direction);

}  // namespace raystep::lessons
