// A whole course's worth of plug-in points written as a student would write them from the
// lessons' READMEs -- in their own way, not the engine's: other formulas, another order of
// operations, no engine function called. The suite loads it (tests/lessons/student_build_test.cpp)
// to check that code which is right but not the engine's passes every lesson's check and gives
// the engine's picture, to the last visible bit: the checks are not so strict that only the
// engine's own arithmetic passes them.
#include <algorithm>
#include <cmath>
#include <map>

#include "student/lesson_api.hpp"

namespace raystep::student {
namespace {

// Lesson 1.
SamplePoints image_points(int x, int y, bool antialias) {
  SamplePoints s;
  const Vec2 centre(x + 0.5, y + 0.5);
  if (!antialias) {
    s.points[0] = centre;
    return s;
  }
  s.count = 4;
  s.points[0] = centre + Vec2(-0.25, -0.25);
  s.points[1] = centre + Vec2(0.25, -0.25);
  s.points[2] = centre + Vec2(-0.25, 0.25);
  s.points[3] = centre + Vec2(0.25, 0.25);
  return s;
}

Ray primary_ray(const Camera& c, double px, double py) {
  const double pixel = c.screen_width / c.width;  // square pixels
  const Vec3 centre = c.position + c.forward * c.screen_distance;
  const Vec3 p =
      centre + c.right() * ((px - 0.5 * c.width) * pixel) + c.up * ((0.5 * c.height - py) * pixel);
  const Vec3 d = p - c.position;
  return {c.position, d / std::sqrt(glm::dot(d, d))};
}

// Lesson 2.
Frame from_direction(const Vec3& d) {
  const double r = std::sqrt(d.x * d.x + d.y * d.y);
  const double len = std::sqrt(r * r + d.z * d.z);
  const double ca = r > 0 ? d.y / r : 1.0, sa = r > 0 ? d.x / r : 0.0;
  const double cb = d.z / len, sb = r / len;
  // Rz(alpha) sends d to (0, r, dz); Rx(beta) sends that to (0, 0, len).
  return Frame::from_rows({ca, -sa, 0, 0, cb * sa, cb * ca, -sb, 0, sb * sa, sb * ca, cb, 0});
}

Frame compose(const Frame& later, const Frame& first) {
  std::array<double, 12> m{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) {
      double sum = j == 3 ? later.at(i, 3) : 0.0;
      for (int k = 0; k < 3; ++k) sum += later.at(i, k) * first.at(k, j);
      m[i * 4 + j] = sum;
    }
  }
  return Frame::from_rows(m);
}

std::optional<TriangleHit> triangle_in_frame(const Vec3& a, const Vec3& b, const Vec3& c) {
  auto edge = [](const Vec3& p, const Vec3& q) { return p.x * q.y - p.y * q.x; };
  const double ab = edge(a, b), bc = edge(b, c), ca = edge(c, a);
  const bool inside = (ab >= 0 && bc >= 0 && ca >= 0) || (ab <= 0 && bc <= 0 && ca <= 0);
  const double sum = ab + bc + ca;
  if (!inside || sum == 0.0) return std::nullopt;
  const Vec3 n = glm::cross(b - a, c - a);
  if (n.z == 0.0) return std::nullopt;
  const double t = glm::dot(n, a) / n.z;
  if (t <= 0.0 || std::isnan(t)) return std::nullopt;
  return TriangleHit{t, ca / sum, ab / sum};
}

// Lesson 3.
Vec3 reflected_in_frame(const Vec3& n) {
  const Vec3 i(0, 0, 1);
  return i - n * (2.0 * n.z);
}

Frame child_frame(const Frame& parent, const Vec3& origin, const Vec3& direction) {
  return plugged::compose(plugged::from_ray(origin, direction), parent);
}

bool beyond_depth_limit(int generation, int depth) { return !(generation < depth); }

// Lesson 4.
std::optional<Refraction> refract(const Vec3& i, const Vec3& n, double n1, double n2) {
  const double cos1 = -glm::dot(i, n);
  const double ratio = n1 / n2;
  const double k = 1.0 - ratio * ratio * (1.0 - cos1 * cos1);
  if (k < 0.0) return std::nullopt;
  const double cos2 = std::sqrt(k);
  return Refraction{ratio * i + (ratio * cos1 - cos2) * n, cos1, cos2};
}

double fresnel(double n1, double n2, double cos1, double cos2) {
  const double s = (n1 * cos1 - n2 * cos2) / (n1 * cos1 + n2 * cos2);
  const double p =
      (n2 * cos1 - n1 * cos2) / (n2 * cos1 + n1 * cos2);  // the sign does not matter: squared
  return (s * s + p * p) / 2.0;
}

PartSplit split_part(TransparencyModel model, const Material& m, double n2, bool tir, double f) {
  PartSplit s;
  if (model == TransparencyModel::simple) {
    s.kr = m.kr;
    s.kt = m.kt;
    return s;
  }
  s.part = m.part() > 0.0 ? m.part() : 0.0;
  if (s.part == 0.0) return s;
  s.metal = n2 > 10000.0;
  if (s.metal || tir) {
    s.kr = s.part;
  } else {
    s.kr = f * s.part;
    s.kt = (1.0 - f) * s.part;
  }
  return s;
}

double attenuation(double delta, double distance) { return std::exp(-(delta * distance)); }

// Lesson 5.
LightTerms light_terms(const Material& m, const Color& c, const Vec3& n, const Vec3& mirror,
                       const Vec3& l, const Color& arriving) {
  LightTerms t;
  t.n_dot_l = glm::dot(n, l);
  if (!(t.n_dot_l > 0.0)) return t;
  t.diffuse = (m.kd * t.n_dot_l) * c * arriving;
  t.cos_alpha = std::max(0.0, glm::dot(mirror, l));
  if (t.cos_alpha > 0.0 && m.ks > 0.0)
    t.specular = arriving * (m.ks * std::pow(t.cos_alpha, m.phong));
  return t;
}

double light_factor(const Light& light, const Vec3& point) {
  if (light.type == LightType::omni) return 1.0;
  const Vec3 d = point - light.position;
  const double len = glm::length(d);
  if (len == 0.0) return 1.0;
  const Vec3 u = d / len;
  const double angle =
      std::atan2(glm::length(glm::cross(u, light.direction)), glm::dot(u, light.direction));
  if (angle > light.cone) return 0.0;
  return light.type == LightType::spot ? 1.0 : 1.0 - angle / light.cone;
}

Vec3 interpolate_normal(const Vec3& na, const Vec3& nb, const Vec3& nc, double u, double v) {
  const Vec3 n = na + u * (nb - na) + v * (nc - na);
  const double len = std::sqrt(glm::dot(n, n));
  return len > 0.0 ? n / len : Vec3(0.0);
}

Vec2 interpolate_uv(const Vec2& ta, const Vec2& tb, const Vec2& tc, double u, double v) {
  return ta + u * (tb - ta) + v * (tc - ta);
}

std::pair<int, int> nearest_texel(int width, int height, const Vec2& uv) {
  const double s = uv.x - std::floor(uv.x), t = uv.y - std::floor(uv.y);
  const int x = std::min(width - 1, int(s * width));
  const int y = std::min(height - 1, int((1.0 - t) * height));
  return {x, y};
}

// Lesson 6.
double surface_transmission(TransparencyModel model, const Material& m, double index, const Vec3& n,
                            const Vec3& direction) {
  if (model == TransparencyModel::simple) return m.kt;
  if (m.part() <= 0.0 || index > 10000.0) return 0.0;
  const Vec3 facing = glm::dot(direction, n) > 0.0 ? -n : n;
  const auto t = plugged::refract(direction, facing, 1.0, index);
  if (!t) return 0.0;
  return m.part() - m.part() * plugged::fresnel(1.0, index, t->cos_incident, t->cos_transmitted);
}

// The absorption: where each absorbing object was entered (a map, where the engine keeps a
// list), the path inside absorbed at the exit, or from the start, or up to the light.
FeelerResult combine_crossings(const std::vector<FeelerCrossing>& crossings,
                               double light_distance) {
  FeelerResult r;
  const FeelerCrossing* previous = nullptr;
  std::map<uint32_t, std::pair<double, size_t>> entered;  // object -> (t, blocker)
  for (const FeelerCrossing& c : crossings) {
    const bool same =
        previous && previous->object == c.object && c.t - previous->t <= 1e-9 * (1.0 + c.t);
    previous = &c;
    if (same) continue;
    r.blockers.push_back(c.triangle);
    r.transmittance *= c.transmission;
    double kept = 1.0;
    if (c.attenuation > 0.0) {
      auto e = entered.find(c.object);
      if (c.entering) {
        if (e == entered.end()) entered[c.object] = {c.t, r.blockers.size() - 1};
      } else {
        kept = std::exp(-c.attenuation * (c.t - (e == entered.end() ? 0.0 : e->second.first)));
        if (e != entered.end()) entered.erase(e);
      }
    }
    r.absorption.push_back(kept);
    r.transmittance *= kept;
  }
  for (const auto& [object, at] : entered) {
    double delta = 0.0;
    for (const FeelerCrossing& c : crossings)
      if (c.object == object) delta = c.attenuation;
    const double kept = std::exp(-delta * std::max(0.0, light_distance - at.first));
    r.absorption[at.second] *= kept;
    r.transmittance *= kept;
  }
  return r;
}

// Lesson 7.
BoundingSphere triangle_sphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 lo = glm::min(glm::min(a, b), c), hi = glm::max(glm::max(a, b), c);
  const Vec3 centre = lo + (hi - lo) * 0.5;
  double r = 0.0;
  for (const Vec3& p : {a, b, c}) r = std::max(r, glm::length(p - centre));
  return {centre, r};
}

BoundingSphere node_sphere(const std::vector<BoundingSphere>& spheres) {
  Vec3 lo = spheres.front().center - spheres.front().radius,
       hi = spheres.front().center + spheres.front().radius;
  for (const auto& s : spheres) {
    lo = glm::min(lo, s.center - s.radius);
    hi = glm::max(hi, s.center + s.radius);
  }
  const Vec3 centre = (lo + hi) * 0.5;
  double r = 0.0;
  for (const auto& s : spheres) r = std::max(r, s.radius + glm::length(s.center - centre));
  return {centre, r};
}

int octant(const Vec3& p, const Vec3& centre) {
  int k = 0;
  if (p.x > centre.x) k += 1;
  if (p.y > centre.y) k += 2;
  if (p.z > centre.z) k += 4;
  return k;
}

bool is_big(double triangle_radius, double node_radius) {
  return 4.0 * triangle_radius > node_radius;
}

bool stays_leaf(size_t triangles, size_t to_split, size_t fullest) {
  if (triangles < 2) return true;
  return to_split != 0 && fullest == to_split;
}

bool sphere_hit(const Vec3& c, double radius, double t_max) {
  if (c.z + radius <= 0.0 || c.z - radius >= t_max) return false;
  return c.x * c.x + c.y * c.y <= radius * radius;
}

}  // namespace
}  // namespace raystep::student

RAYSTEP_PLUG_IN(p) {
  using namespace raystep::student;
  p.image_points = image_points;
  p.primary_ray = primary_ray;
  p.from_direction = from_direction;
  p.compose = compose;
  p.triangle_in_frame = triangle_in_frame;
  p.reflected_in_frame = reflected_in_frame;
  p.child_frame = child_frame;
  p.beyond_depth_limit = beyond_depth_limit;
  p.refract = refract;
  p.fresnel = fresnel;
  p.split_part = split_part;
  p.attenuation = attenuation;
  p.light_terms = light_terms;
  p.light_factor = light_factor;
  p.interpolate_normal = interpolate_normal;
  p.interpolate_uv = interpolate_uv;
  p.nearest_texel = nearest_texel;
  p.surface_transmission = surface_transmission;
  p.combine_crossings = combine_crossings;
  p.triangle_sphere = triangle_sphere;
  p.node_sphere = node_sphere;
  p.octant = octant;
  p.is_big = is_big;
  p.stays_leaf = stays_leaf;
  p.sphere_hit = sphere_hit;
}
