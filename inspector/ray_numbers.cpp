#include "ray_numbers.hpp"

#include <algorithm>

namespace raystep::inspect {

namespace {

// A ray's colour enters its parent's as weight x colour, per channel: the weight is the product
// the tracer kept (Tracer::child), and after a dispersive refraction each channel takes its own
// share of the wavelength, the weight holding the largest (the Tracer's `share`). So the factor
// per channel is weight x spectral_weight / max(spectral_weight); for white light, the weight.
Color channel_factor(const RayStart& s) {
  const Color& share = s.spectral_weight;
  const double largest = std::max({share.r, share.g, share.b});
  return largest > 0 ? s.weight * share / largest : Color(0.0);
}

// The light term that a feeler let through, as its surface ray added it (Tracer::local_lighting):
// diffuse + specular of the light the feeler was cast towards.
Color light_term_of(const RayNode& surface_ray, int feeler) {
  for (const LightRecord& l : surface_ray.lights) {
    if (l.feeler == feeler) return l.diffuse + l.specular;
  }
  return Color(0.0);
}

}  // namespace

std::vector<RayNumbers> ray_numbers(const Sample& sample, int sample_count) {
  const double share_of_pixel = 1.0 / std::max(1, sample_count);
  std::vector<RayNumbers> out(sample.rays.size());
  for (size_t i = 0; i < sample.rays.size(); ++i) {
    const RayNode& n = sample.rays[i];
    RayNumbers& r = out[i];
    r.color = n.result.color;
    r.weight = n.start.weight;
    if (n.surface) r.t = n.surface->t;
    const bool feeler = n.start.kind == RayKind::shadow;
    if (feeler && n.start.parent >= 0 && n.start.parent < static_cast<int>(sample.rays.size())) {
      // A feeler's colour is what it let through (a grey transmittance), which the surface ray
      // multiplied into its light's term: the feeler's part of the pixel is that term, as the
      // surface ray's colour carried it (its attenuation, then its own weight).
      const RayNode& surface_ray = sample.rays[n.start.parent];
      r.contribution = share_of_pixel * channel_factor(surface_ray.start) *
                       surface_ray.result.attenuation * light_term_of(surface_ray, n.id);
      r.own_contribution = r.contribution;
      continue;
    }
    r.contribution = share_of_pixel * channel_factor(n.start) * n.result.color;
    // Its own part: the colour less what its children brought (RayResult: colour = attenuation
    // x (local + reflected + transmitted), and the local term holds each feeler's light term).
    Color from_children = n.result.reflected + n.result.transmitted;
    for (const LightRecord& l : n.lights) {
      if (l.feeler >= 0) from_children += l.diffuse + l.specular;
    }
    r.own_contribution = share_of_pixel * channel_factor(n.start) *
                         (n.result.color - n.result.attenuation * from_children);
  }
  return out;
}

}  // namespace raystep::inspect
