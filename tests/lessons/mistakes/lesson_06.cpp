// Lesson 6's classic mistakes.
#include "mistakes.hpp"

namespace {

using namespace raystep;

// The first blocker only: the feeler stops at the first surface and takes its share for the
// whole way, so the light behind the glass ball's first surface is never dimmed by its second.
FeelerResult first_blocker(const std::vector<FeelerCrossing>& crossings, double) {
  FeelerResult r;
  if (crossings.empty()) return r;
  r.transmittance = crossings.front().transmission;
  r.blockers.push_back(crossings.front().triangle);
  r.absorption.push_back(1.0);
  return r;
}

// The normal not flipped: Snell's law with the face normal as it comes, so at the surface where
// the feeler leaves the glass the normal faces the wrong side.
double normal_as_given(TransparencyModel model, const Material& m, double index, const Vec3& n,
                       const Vec3& direction) {
  if (model == TransparencyModel::simple) return m.kt;
  const double part = m.part();
  if (part <= 0.0 || index > kMetalIndex) return 0.0;
  const auto t =
      plugged::refract(direction, n, 1.0, index);  // should face the feeler: -n when leaving
  if (!t) return 0.0;
  return part * (1.0 - plugged::fresnel(1.0, index, t->cos_incident, t->cos_transmitted));
}

// Transmissions added: each surface's share summed, as if the light could pass twice as well
// through two panes as through one.
FeelerResult added(const std::vector<FeelerCrossing>& crossings, double light_distance) {
  FeelerResult r = combine_crossings(crossings, light_distance);
  r.transmittance = 0.0;
  for (size_t i = 0; i < crossings.size(); ++i) {
    const bool same_crossing = i > 0 && crossings[i - 1].object == crossings[i].object &&
                               crossings[i].t - crossings[i - 1].t <= 1e-9 * (1.0 + crossings[i].t);
    if (!same_crossing) r.transmittance += crossings[i].transmission;  // should be *=
  }
  return r;
}

// Part alone: the material's share without Fresnel's reflection at the surface.
double no_fresnel(TransparencyModel model, const Material& m, double index, const Vec3&,
                  const Vec3&) {
  if (model == TransparencyModel::simple) return m.kt;
  return m.part() <= 0.0 || index > kMetalIndex ? 0.0 : m.part();
}

// No merge: every hit is a crossing, so a feeler through a shared edge crosses the surface twice.
FeelerResult every_hit(const std::vector<FeelerCrossing>& crossings, double) {
  FeelerResult r;
  for (const auto& c : crossings) {
    r.blockers.push_back(c.triangle);
    r.absorption.push_back(1.0);  // and no absorption: a second mistake, found later
    r.transmittance *= c.transmission;
  }
  return r;
}

}  // namespace

RAYSTEP_MISTAKE(first_blocker_only) { p.combine_crossings = first_blocker; }
RAYSTEP_MISTAKE(normal_not_flipped) { p.surface_transmission = normal_as_given; }
RAYSTEP_MISTAKE(transmissions_added) { p.combine_crossings = added; }
RAYSTEP_MISTAKE(part_without_fresnel) { p.surface_transmission = no_fresnel; }
RAYSTEP_MISTAKE(shared_edge_counted_twice) { p.combine_crossings = every_hit; }
