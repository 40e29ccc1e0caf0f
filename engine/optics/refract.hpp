#pragma once
// Lesson 4: Snell's law, n1 sin(a1) = n2 sin(a2).
// With unit incident direction I, unit normal N facing the incident side (N.I < 0),
// eta = n1 / n2 and cos1 = -N.I:
//   sin2^2 = eta^2 (1 - cos1^2)
//   cos2   = sqrt(1 - sin2^2)           (a negative radicand: total internal reflection)
//   T      = eta I + (eta cos1 - cos2) N
// T is unit, lies in the plane of I and N, and bends towards N when n2 > n1.
#include <optional>

#include "core/vec.hpp"

namespace raystep {

struct Refraction {
  Vec3 direction;
  double cos_incident;     // cos1
  double cos_transmitted;  // cos2
};

// Returns nothing on total internal reflection. `n` must face the incident side.
std::optional<Refraction> refract(const Vec3& i, const Vec3& n, double n1, double n2);

// The critical angle of incidence beyond which light going from n1 to n2 < n1 is totally
// reflected: asin(n2 / n1). Returns nothing when n2 >= n1 (no such angle).
std::optional<double> critical_angle(double n1, double n2);

}  // namespace raystep
