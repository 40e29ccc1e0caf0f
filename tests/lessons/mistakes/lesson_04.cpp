// Lesson 4's classic mistakes, each written as a student would write it.
#include <cmath>

#include "mistakes.hpp"
#include "optics/attenuation.hpp"
#include "optics/refract.hpp"

namespace {

using namespace raystep;

// Snell's law with the indices the wrong way round: eta = n2 / n1.
std::optional<Refraction> refract_swapped(const Vec3& i, const Vec3& n, double n1, double n2) {
  const double eta = n2 / n1;  // should be n1 / n2
  const double cos1 = -glm::dot(n, i);
  const double sin2_sq = eta * eta * (1.0 - cos1 * cos1);
  if (sin2_sq > 1.0) return std::nullopt;
  const double cos2 = std::sqrt(1.0 - sin2_sq);
  return Refraction{eta * i + (eta * cos1 - cos2) * n, cos1, cos2};
}

// No total-internal-reflection branch: beyond the critical angle the square root is NaN.
std::optional<Refraction> refract_always(const Vec3& i, const Vec3& n, double n1, double n2) {
  const double eta = n1 / n2;
  const double cos1 = -glm::dot(n, i);
  const double cos2 = std::sqrt(1.0 - eta * eta * (1.0 - cos1 * cos1));
  return Refraction{eta * i + (eta * cos1 - cos2) * n, cos1, cos2};
}

// The normal term with the wrong sign: the ray bends the wrong way.
std::optional<Refraction> refract_plus(const Vec3& i, const Vec3& n, double n1, double n2) {
  const double eta = n1 / n2;
  const double cos1 = -glm::dot(n, i);
  const double sin2_sq = eta * eta * (1.0 - cos1 * cos1);
  if (sin2_sq > 1.0) return std::nullopt;
  const double cos2 = std::sqrt(1.0 - sin2_sq);
  return Refraction{eta * i + (eta * cos1 + cos2) * n, cos1, cos2};  // should be eta cos1 - cos2
}

// The s and p terms added, not averaged.
double fresnel_sum(double n1, double n2, double cos1, double cos2) {
  const double rs = (n1 * cos1 - n2 * cos2) / (n1 * cos1 + n2 * cos2);
  const double rp = (n1 * cos2 - n2 * cos1) / (n1 * cos2 + n2 * cos1);
  return rs * rs + rp * rp;  // should be half of it
}

// The refraction model without the metal rule.
PartSplit split_without_metal(TransparencyModel model, const Material& m, double n2, bool tir,
                              double f) {
  (void)n2;
  PartSplit s;
  if (model == TransparencyModel::simple) {
    s.kr = m.kr;
    s.kt = m.kt;
    return s;
  }
  s.part = std::max(0.0, m.part());
  if (s.part <= 0.0) return s;
  if (tir) {
    s.kr = s.part;
    return s;
  }
  s.kr = s.part * f;
  s.kt = s.part * (1.0 - f);
  return s;
}

// Kr and Kt swapped: F sent to the transmitted ray.
PartSplit split_swapped(TransparencyModel model, const Material& m, double n2, bool tir, double f) {
  PartSplit s = split_part(model, m, n2, tir, f);
  if (model == TransparencyModel::refraction && !s.metal && !tir) std::swap(s.kr, s.kt);
  return s;
}

// exp(+delta d): the glass glows brighter the thicker it is.
double attenuation_grows(double delta, double distance) { return std::exp(delta * distance); }

}  // namespace

RAYSTEP_MISTAKE(swapped_indices) { p.refract = refract_swapped; }
RAYSTEP_MISTAKE(no_total_internal_reflection) { p.refract = refract_always; }
RAYSTEP_MISTAKE(normal_term_sign) { p.refract = refract_plus; }
RAYSTEP_MISTAKE(fresnel_not_averaged) { p.fresnel = fresnel_sum; }
RAYSTEP_MISTAKE(metal_rule_missing) { p.split_part = split_without_metal; }
RAYSTEP_MISTAKE(kr_kt_swapped) { p.split_part = split_swapped; }
RAYSTEP_MISTAKE(attenuation_grows) { p.attenuation = attenuation_grows; }
