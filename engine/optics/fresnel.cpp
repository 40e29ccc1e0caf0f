#include "optics/fresnel.hpp"

#include <cmath>

namespace raystep {

double fresnel_unpolarised(double n1, double n2, double cos1, double cos2) {
  const double rs = (n1 * cos1 - n2 * cos2) / (n1 * cos1 + n2 * cos2);
  const double rp = (n1 * cos2 - n2 * cos1) / (n1 * cos2 + n2 * cos1);
  return 0.5 * (rs * rs + rp * rp);
}

double fresnel_unpolarised_angles(double a1, double a2) {
  const double s = std::sin(a1 - a2) / std::sin(a1 + a2);
  const double t = std::tan(a1 - a2) / std::tan(a1 + a2);
  return 0.5 * (s * s + t * t);
}

}  // namespace raystep
