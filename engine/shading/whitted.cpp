#include "shading/whitted.hpp"

#include <cmath>

namespace raystep {

LightTerms light_terms(const Material& m, const Color& c, const Vec3& n, const Vec3& mirror,
                       const Vec3& to_light, const Color& arriving) {
  LightTerms t;
  t.n_dot_l = glm::dot(n, to_light);
  if (t.n_dot_l <= 0.0) return t;  // the light is behind the surface
  t.diffuse = m.kd * c * arriving * t.n_dot_l;
  t.cos_alpha = std::max(0.0, glm::dot(mirror, to_light));
  if (t.cos_alpha > 0.0 && m.ks > 0.0)
    t.specular = m.ks * arriving * std::pow(t.cos_alpha, m.phong);
  return t;
}

}  // namespace raystep
