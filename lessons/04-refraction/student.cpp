// Lesson 4: your refraction. Write the four functions below, then run, from the repository's root,
//
//     ./scripts/lesson.sh 04
//
// which builds this file, checks your functions against the engine, renders the lesson's scene
// with your code (out/lesson-04-yours.png) and, where your picture differs from the engine's,
// shows the first ray where your ray tree leaves the engine's. Until a function is written,
// raystep-student uses the engine's own and says so.
//
// The engine calls them in this order at every surface of the refraction model that passes
// light on: refract, then (when there is a refracted ray) fresnel, then split_part; and
// attenuation for every ray that has travelled through a medium. The lesson's README,
// section 2, derives what to compute.
#include "student/lesson_api.hpp"

namespace raystep::student {

// The refracted direction of a ray crossing from index n1 into index n2.
//   incident: the unit direction of the incident ray (the engine passes (0, 0, 1): it works in
//             the ray's own frame, lesson 2);
//   normal:   the unit normal of the surface, on the incident side (normal . incident < 0);
//   n1, n2:   the refraction index before and beyond the surface.
// Returns the unit refracted direction together with cos_incident (cosine of the angle of
// incidence) and cos_transmitted (cosine of the angle of refraction), both in [0, 1]; or
// std::nullopt when no light gets through (README section 2: when does that happen?).
std::optional<Refraction> refract(const Vec3& incident, const Vec3& normal, double n1, double n2) {
  (void)incident;
  (void)normal;
  (void)n1;
  (void)n2;
  not_written_yet();  // replace this line with your code
}

// The Fresnel reflectance F of a smooth boundary for unpolarised light: the share of the light,
// between 0 and 1, that is reflected when it crosses from index n1 into index n2.
//   cos1, cos2: cos_incident and cos_transmitted of the refraction (as your refract returns
//               them); cos1 = cos2 = 1 at normal incidence, which must work too.
double fresnel(double n1, double n2, double cos1, double cos2) {
  (void)n1;
  (void)n2;
  (void)cos1;
  (void)cos2;
  not_written_yet();  // replace this line with your code
}

// How a surface shares its light between the reflected ray (kr) and the transmitted ray (kt).
//   model:   TransparencyModel::simple or TransparencyModel::refraction (README section 2);
//   m:       the surface's material (m.kr, m.kt, and m.part() = what the local terms leave);
//   n2:      the refraction index beyond the surface (above kMetalIndex: a metal);
//   total_internal_reflection: true when your refract found no refracted ray;
//   fresnel: F of this crossing; meaningful only for the refraction model, when the material
//            passes light on, the surface is no metal and there is no total internal reflection.
// Returns PartSplit{part, kr, kt, metal}: part is m.part() (clamped at 0) in the refraction
// model and 0 in the simple one; metal says that the metal rule decided the split.
PartSplit split_part(TransparencyModel model, const Material& m, double n2,
                     bool total_internal_reflection, double fresnel) {
  (void)model;
  (void)m;
  (void)n2;
  (void)total_internal_reflection;
  (void)fresnel;
  not_written_yet();  // replace this line with your code
}

// The share of the light, between 0 and 1, that survives a path of length `distance` through a
// medium of attenuation coefficient `delta` (0 in air).
double attenuation(double delta, double distance) {
  (void)delta;
  (void)distance;
  not_written_yet();  // replace this line with your code
}

}  // namespace raystep::student

RAYSTEP_PLUG_IN(p) {
  p.refract = raystep::student::refract;
  p.fresnel = raystep::student::fresnel;
  p.split_part = raystep::student::split_part;
  p.attenuation = raystep::student::attenuation;
}
