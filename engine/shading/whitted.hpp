#pragma once
// Lesson 5: the Whitted lighting model (SPEC 5), per colour channel:
//
//   I = Ka Ia C  +  Kd C sum_j Ij (N.Lj)  +  Ks sum_j Ij cos^p(alpha_j)  +  Kr Ir  +  Kt It
//       ambient     diffuse (Lambert)        specular (Phong)              from the recursion
//
// N: the shading normal turned towards the viewer; Lj: unit direction to light j; alpha_j: the
// angle between Lj and the mirror direction of the view ray. Ij is the light as it arrives,
// after its spot factor and, at stage shadows, its shadow feeler. The specular highlight has
// the light's colour, not the surface's. Lights behind the surface (N.L <= 0) add nothing.
#include "core/color.hpp"
#include "scene/material.hpp"

namespace raystep {

struct LightTerms {
  double n_dot_l = 0.0;    // cos of the angle of incidence of the light
  double cos_alpha = 0.0;  // cos of the angle between L and the mirror direction (clamped >= 0)
  Color diffuse{0.0};      // Kd C Ij (N.L)
  Color specular{0.0};     // Ks Ij cos^p(alpha)
};

// n: unit shading normal facing the viewer; mirror: unit mirror direction of the view ray;
// to_light: unit direction to the light; arriving: Ij.
LightTerms light_terms(const Material& m, const Color& c, const Vec3& n, const Vec3& mirror,
                       const Vec3& to_light, const Color& arriving);

inline Color ambient_term(const Material& m, const Color& c, const Color& ia) {
  return m.ka * ia * c;
}

}  // namespace raystep
