// Lesson 5's classic mistakes, each written as a student would write it.
#include <cmath>

#include "mistakes.hpp"
#include "shading/lights.hpp"
#include "shading/surface_normal.hpp"
#include "shading/whitted.hpp"

namespace {

using namespace raystep;

// N.L not clamped: a light behind the surface takes light away.
LightTerms terms_unclamped(const Material& m, const Color& c, const Vec3& n, const Vec3& mirror,
                           const Vec3& l, const Color& arriving) {
  LightTerms t;
  t.n_dot_l = glm::dot(n, l);
  t.diffuse = m.kd * c * arriving * t.n_dot_l;  // no test of N.L <= 0
  t.cos_alpha = std::max(0.0, glm::dot(mirror, l));
  t.specular = m.ks * arriving * std::pow(t.cos_alpha, m.phong);
  return t;
}

// The highlight in the surface's colour: Ks C Ij cos^p(alpha).
LightTerms terms_coloured_highlight(const Material& m, const Color& c, const Vec3& n,
                                    const Vec3& mirror, const Vec3& l, const Color& arriving) {
  LightTerms t = light_terms(m, c, n, mirror, l, arriving);
  t.specular *= c;
  return t;
}

// Blinn's half-way vector instead of Phong's mirror direction (the view direction V recovered
// from the mirror direction: V = 2 (N.R) N - R).
LightTerms terms_blinn(const Material& m, const Color& c, const Vec3& n, const Vec3& mirror,
                       const Vec3& l, const Color& arriving) {
  LightTerms t;
  t.n_dot_l = glm::dot(n, l);
  if (t.n_dot_l <= 0.0) return t;
  t.diffuse = m.kd * c * arriving * t.n_dot_l;
  const Vec3 view = 2.0 * glm::dot(n, mirror) * n - mirror;
  const Vec3 h = glm::normalize(l + view);
  t.cos_alpha = std::max(0.0, glm::dot(n, h));
  if (t.cos_alpha > 0.0 && m.ks > 0.0)
    t.specular = m.ks * arriving * std::pow(t.cos_alpha, m.phong);
  return t;
}

// The spot's cone: the cosine of the angle compared with the cone's half-angle in radians.
double factor_cone_cosine(const Light& light, const Vec3& point) {
  if (light.type == LightType::omni) return 1.0;
  const Vec3 u = glm::normalize(point - light.position);
  const double cos_angle = glm::dot(u, light.direction);
  if (cos_angle < light.cone) return 0.0;  // should compare the angle with light.cone
  const double angle = std::acos(std::min(1.0, cos_angle));
  return light.type == LightType::spot ? 1.0 : 1.0 - angle / light.cone;
}

// The fall-off the wrong way round: dark on the axis, bright at the edge.
double factor_falloff_reversed(const Light& light, const Vec3& point) {
  const double f = spot_factor(light, point);
  if (light.type != LightType::spot_falloff || f == 0.0) return f;
  return 1.0 - f;  // angle / Lim
}

// The blend of the corner normals, not normalised.
Vec3 normal_unnormalised(const Vec3& na, const Vec3& nb, const Vec3& nc, double u, double v) {
  return (1.0 - u - v) * na + u * nb + v * nc;
}

// u and v swapped in the texture coordinates.
Vec2 uv_swapped(const Vec2& ta, const Vec2& tb, const Vec2& tc, double u, double v) {
  return (1.0 - u - v) * ta + v * tb + u * tc;
}

// u and v swapped in the normal.
Vec3 normal_swapped(const Vec3& na, const Vec3& nb, const Vec3& nc, double u, double v) {
  return interpolate_normal(na, nb, nc, v, u);
}

// The nearest texel with v not turned upside down (row 0 is the top of the image).
std::pair<int, int> texel_v_not_flipped(int width, int height, const Vec2& uv) {
  const double s = uv.x - std::floor(uv.x), t = uv.y - std::floor(uv.y);
  return {std::min(width - 1, static_cast<int>(s * width)),
          std::min(height - 1, static_cast<int>(t * height))};
}

// The nearest texel rounded instead of floored.
std::pair<int, int> texel_rounded(int width, int height, const Vec2& uv) {
  const double s = uv.x - std::floor(uv.x), t = 1.0 - (uv.y - std::floor(uv.y));
  return {std::min(width - 1, static_cast<int>(std::lround(s * width))),
          std::min(height - 1, static_cast<int>(std::lround(t * height)))};
}

}  // namespace

RAYSTEP_MISTAKE(n_dot_l_not_clamped) { p.light_terms = terms_unclamped; }
RAYSTEP_MISTAKE(color_in_specular) { p.light_terms = terms_coloured_highlight; }
RAYSTEP_MISTAKE(blinn_not_phong) { p.light_terms = terms_blinn; }
RAYSTEP_MISTAKE(spot_cone_cosine) { p.light_factor = factor_cone_cosine; }
RAYSTEP_MISTAKE(falloff_reversed) { p.light_factor = factor_falloff_reversed; }
RAYSTEP_MISTAKE(unnormalised_normal) { p.interpolate_normal = normal_unnormalised; }
RAYSTEP_MISTAKE(normal_u_v_swapped) { p.interpolate_normal = normal_swapped; }
RAYSTEP_MISTAKE(uv_swapped) { p.interpolate_uv = uv_swapped; }
RAYSTEP_MISTAKE(texel_v_not_flipped) { p.nearest_texel = texel_v_not_flipped; }
RAYSTEP_MISTAKE(texel_rounded) { p.nearest_texel = texel_rounded; }
