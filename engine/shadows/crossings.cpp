#include "shadows/crossings.hpp"

#include "optics/transparency.hpp"
#include "plugins/plug_ins.hpp"

namespace raystep {

double surface_transmission(TransparencyModel model, const Material& m, double index, const Vec3& n,
                            const Vec3& direction) {
  if (model == TransparencyModel::simple) return m.kt;
  const double part = m.part();
  if (part <= 0.0 || index > kMetalIndex) return 0.0;
  // Snell's law needs the normal on the side the feeler comes from.
  const Vec3 facing = glm::dot(direction, n) < 0.0 ? n : -n;
  const auto t = plugged::refract(direction, facing, 1.0, index);
  if (!t) return 0.0;
  return part * (1.0 - plugged::fresnel(1.0, index, t->cos_incident, t->cos_transmitted));
}

FeelerResult combine_crossings(const std::vector<FeelerCrossing>& crossings) {
  FeelerResult r;
  for (size_t i = 0; i < crossings.size(); ++i) {
    const FeelerCrossing& c = crossings[i];
    const bool same_crossing = i > 0 && !r.blockers.empty() && crossings[i - 1].object == c.object &&
                               c.t - crossings[i - 1].t <= 1e-9 * (1.0 + c.t);
    if (same_crossing) continue;
    r.blockers.push_back(c.triangle);
    r.transmittance *= c.transmission;
  }
  return r;
}

}  // namespace raystep
