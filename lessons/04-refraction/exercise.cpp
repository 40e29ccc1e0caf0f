// Lesson 4 exercise: how much light a smooth boundary reflects (the Fresnel reflectance).
//
// Light goes from a medium of index n1 into one of index n2; the cosine of its angle of
// incidence (measured from the normal) is cos1, in (0, 1]. Return F, the reflected share:
//   1. Snell's law, n1 sin a1 = n2 sin a2, gives  sin2^2 = (n1 / n2)^2 (1 - cos1^2).
//   2. If sin2^2 > 1 there is no refracted ray: total internal reflection, return 1.
//   3. Otherwise cos2 = sqrt(1 - sin2^2), and with the s- and p-polarised amplitudes
//        rs = (n1 cos1 - n2 cos2) / (n1 cos1 + n2 cos2)
//        rp = (n1 cos2 - n2 cos1) / (n1 cos2 + n2 cos1)
//      F = (rs^2 + rp^2) / 2.
// Check yourself: glass (1.5) in air at normal incidence reflects ((1.5 - 1) / 2.5)^2 = 4 %.
//
// Then run:   ctest --test-dir build -R lesson_04
// Until you do, the check is skipped.
#include "lessons/exercises.hpp"

namespace raystep::lessons {

std::optional<double> fresnel_reflectance(double n1, double n2, double cos1) {
  (void)n1;
  (void)n2;
  (void)cos1;
  // Your code here.
  return std::nullopt;  // delete this line when your code returns F
}

}  // namespace raystep::lessons
