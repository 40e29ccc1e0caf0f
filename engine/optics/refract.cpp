#include "optics/refract.hpp"

#include <cmath>

namespace raystep {

std::optional<Refraction> refract(const Vec3& i, const Vec3& n, double n1, double n2) {
  const double eta = n1 / n2;
  const double cos1 = -glm::dot(n, i);
  const double sin2_sq = eta * eta * (1.0 - cos1 * cos1);
  if (sin2_sq > 1.0) return std::nullopt;  // total internal reflection
  const double cos2 = std::sqrt(1.0 - sin2_sq);
  return Refraction{eta * i + (eta * cos1 - cos2) * n, cos1, cos2};
}

std::optional<double> critical_angle(double n1, double n2) {
  if (n2 >= n1) return std::nullopt;
  return std::asin(n2 / n1);
}

}  // namespace raystep
