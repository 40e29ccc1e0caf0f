#include "optics/transparency.hpp"

#include "optics/fresnel.hpp"
#include "optics/reflect.hpp"
#include "optics/refract.hpp"

namespace raystep {

SecondaryRays secondary_rays_in_frame(TransparencyModel model, const Material& m, const Vec3& n,
                                      double n1, double n2) {
  const Vec3 i{0.0, 0.0, 1.0};
  SecondaryRays s;
  s.reflected = reflect_in_frame(n);
  if (model == TransparencyModel::simple) {
    s.kr = m.kr;
    s.kt = m.kt;
    if (s.kt > 0.0) s.transmitted = i;
    return s;
  }
  s.part = std::max(0.0, m.part());
  if (s.part <= 0.0) return s;
  if (n2 > kMetalIndex) {
    s.metal = true;
    s.kr = s.part;
    return s;
  }
  const auto t = refract(i, n, n1, n2);
  if (!t) {
    s.total_internal_reflection = true;
    s.kr = s.part;
    return s;
  }
  const double f = fresnel_unpolarised(n1, n2, t->cos_incident, t->cos_transmitted);
  s.fresnel = f;
  s.kr = s.part * f;
  s.kt = s.part * (1.0 - f);
  s.transmitted = glm::normalize(t->direction);
  return s;
}

}  // namespace raystep
