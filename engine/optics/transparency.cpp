#include "optics/transparency.hpp"

#include "optics/fresnel.hpp"
#include "optics/reflect.hpp"
#include "optics/refract.hpp"
#include "plugins/plug_ins.hpp"

namespace raystep {

PartSplit split_part(TransparencyModel model, const Material& m, double n2,
                     bool total_internal_reflection, double fresnel) {
  PartSplit s;
  if (model == TransparencyModel::simple) {
    s.kr = m.kr;
    s.kt = m.kt;
    return s;
  }
  s.part = std::max(0.0, m.part());
  if (s.part <= 0.0) return s;
  if (n2 > kMetalIndex) {
    s.metal = true;
    s.kr = s.part;
    return s;
  }
  if (total_internal_reflection) {
    s.kr = s.part;
    return s;
  }
  s.kr = s.part * fresnel;
  s.kt = s.part * (1.0 - fresnel);
  return s;
}

SecondaryRays secondary_rays_in_frame(TransparencyModel model, const Material& m, const Vec3& n,
                                      double n1, double n2) {
  const Vec3 i{0.0, 0.0, 1.0};
  SecondaryRays s;
  s.reflected = plugged::reflected_in_frame(n);
  // Snell and Fresnel only where the split needs them: the refraction model, a surface that
  // passes some light on (Part > 0), and no metal. Opaque surfaces, most of a scene, skip both.
  const bool bends = model == TransparencyModel::refraction && m.part() > 0.0 && n2 <= kMetalIndex;
  const std::optional<Refraction> t = bends ? plugged::refract(i, n, n1, n2) : std::nullopt;
  if (t) s.fresnel = plugged::fresnel(n1, n2, t->cos_incident, t->cos_transmitted);
  const PartSplit split = plugged::split_part(model, m, n2, bends && !t, s.fresnel.value_or(0.0));
  s.part = split.part;
  s.kr = split.kr;
  s.kt = split.kt;
  s.metal = split.metal;
  s.total_internal_reflection = bends && !t;
  if (s.kt > 0.0)
    s.transmitted = model == TransparencyModel::simple ? i : glm::normalize(t ? t->direction : i);
  return s;
}

}  // namespace raystep
