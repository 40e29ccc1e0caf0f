// Lesson 5 exercise: what one light adds to a surface point in the Whitted model.
//
// Return the diffuse plus the specular term of ONE light, per colour channel (SPEC 5):
//     Kd * C * Ij * (N.L)  +  Ks * Ij * cos^p(alpha)
// with m.kd = Kd, m.ks = Ks, m.phong = p, c = C (the surface colour or texel), arriving = Ij
// (the light as it arrives), n = N (unit, facing the viewer), to_light = L (unit) and
// cos(alpha) = mirror.L, mirror being the unit mirror direction of the view ray.
// Two rules: a light behind the surface (N.L <= 0) adds nothing at all, and a negative
// cos(alpha) counts as 0. The highlight has the light's colour, not the surface's.
// Colours multiply channel by channel: Color is a glm::dvec3, so c * arriving does that.
//
// Then run:   ctest --test-dir build -R lesson_05
// Until you do, the check is skipped.
#include <cmath>

#include "lessons/exercises.hpp"

namespace raystep::lessons {

std::optional<Color> diffuse_plus_specular(const Material& m, const Color& c, const Vec3& n,
                                           const Vec3& mirror, const Vec3& to_light,
                                           const Color& arriving) {
  (void)m;
  (void)c;
  (void)n;
  (void)mirror;
  (void)to_light;
  (void)arriving;
  // Your code here.
  return std::nullopt;  // delete this line when your code returns the two terms' sum
}

}  // namespace raystep::lessons
