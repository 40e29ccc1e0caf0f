#include "shadows/crossings.hpp"

#include <algorithm>
#include <cmath>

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

FeelerResult combine_crossings(const std::vector<FeelerCrossing>& crossings,
                               double light_distance) {
  FeelerResult r;
  // The absorbing objects the feeler is inside: where it entered each, and which blocker that was.
  struct Inside {
    uint32_t object;
    double t;
    size_t blocker;
    double attenuation;
  };
  std::vector<Inside> inside;
  for (size_t i = 0; i < crossings.size(); ++i) {
    const FeelerCrossing& c = crossings[i];
    const bool same_crossing = i > 0 && !r.blockers.empty() &&
                               crossings[i - 1].object == c.object &&
                               c.t - crossings[i - 1].t <= 1e-9 * (1.0 + c.t);
    if (same_crossing) continue;
    r.blockers.push_back(c.triangle);
    r.transmittance *= c.transmission;
    double absorbed = 1.0;
    if (c.attenuation > 0.0) {
      const auto in = std::find_if(inside.begin(), inside.end(),
                                   [&](const Inside& k) { return k.object == c.object; });
      if (c.entering && in == inside.end()) {
        inside.push_back({c.object, c.t, r.blockers.size() - 1, c.attenuation});
      } else if (!c.entering) {
        const double from = in == inside.end() ? 0.0 : in->t;  // never entered: started inside
        absorbed = std::exp(-c.attenuation * (c.t - from));
        if (in != inside.end()) inside.erase(in);
      }
    }
    r.absorption.push_back(absorbed);
    r.transmittance *= absorbed;
  }
  // Objects still entered hold the light: absorbed up to it.
  for (const Inside& k : inside) {
    const double absorbed = std::exp(-k.attenuation * std::max(0.0, light_distance - k.t));
    r.absorption[k.blocker] *= absorbed;
    r.transmittance *= absorbed;
  }
  return r;
}

}  // namespace raystep
