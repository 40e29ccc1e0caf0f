#pragma once
// Lesson 4: the Fresnel reflectance of a smooth boundary for unpolarised light: the share of
// the light that is reflected; 1 - F is transmitted. SPEC 4 writes it with angles,
//   F = 1/2 [ sin^2(a1 - a2) / sin^2(a1 + a2) + tan^2(a1 - a2) / tan^2(a1 + a2) ],
// which is 0/0 at normal incidence. The same two terms written with cosines (the s- and
// p-polarised amplitudes) are defined everywhere, and that is the form computed:
//   rs = (n1 cos1 - n2 cos2) / (n1 cos1 + n2 cos2)
//   rp = (n1 cos2 - n2 cos1) / (n1 cos2 + n2 cos1)
//   F  = (rs^2 + rp^2) / 2
// At normal incidence F = ((n1 - n2) / (n1 + n2))^2 (4% for glass in air); at grazing
// incidence (cos1 -> 0) F -> 1.
namespace raystep {

// cos1, cos2: cosines of the angles of incidence and of refraction (from refract()).
double fresnel_unpolarised(double n1, double n2, double cos1, double cos2);

// The angle form of SPEC 4, for a1 > 0 (used by the tests to check the two agree).
double fresnel_unpolarised_angles(double a1, double a2);

}  // namespace raystep
