// Lesson 5's checks: light_terms (the Whitted diffuse and specular terms of one light),
// light_factor (omni, spot and spot_falloff), interpolate_normal and interpolate_uv (Phong
// interpolation over a triangle) and nearest_texel (the nearest filter's texel). Each compares the
// student's function with the engine's on landmarks and random inputs, and names a classic
// mistake when the wrong answer has its signature (lessons/05-shading/README.md, section 2).
#include <array>
#include <cmath>
#include <random>

#include "optics/reflect.hpp"
#include "shading/lights.hpp"
#include "shading/surface_normal.hpp"
#include "shading/texture.hpp"
#include "shading/whitted.hpp"
#include "student/check.hpp"

namespace raystep::student {

namespace {

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    if (glm::length(v) > 1e-3) return glm::normalize(v);
  }
}

// ---- light_terms -----------------------------------------------------------------------------

struct TermsInput {
  Material m;
  Color c, arriving;
  Vec3 n, mirror, to_light;
  std::string what;
};

// As the tracer makes them, in the view ray's frame: the view ray is +Z, the normal faces it
// (n.z < 0), the mirror direction is reflect_in_frame(n); the light anywhere, in front of the
// surface or behind it. Landmarks first: the light along the mirror direction, along the normal,
// and behind the surface.
std::vector<TermsInput> terms_inputs() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<TermsInput> in;
  for (int k = 0; k < 20000; ++k) {
    TermsInput t;
    t.m.ka = 0.2 * u(rng);
    t.m.kd = (1.0 - t.m.ka) * u(rng);
    t.m.ks = 1.0 - t.m.ka - t.m.kd;
    t.m.phong = 1.0 + 199.0 * u(rng);
    t.c = {u(rng), u(rng), u(rng)};
    t.arriving = {u(rng), u(rng), u(rng)};
    t.n = random_unit(rng);
    if (t.n.z > 0.0) t.n = -t.n;
    t.mirror = reflect_in_frame(t.n);
    t.to_light = random_unit(rng);
    if (k == 0) t.to_light = t.mirror, t.what = "the light straight along the mirror direction";
    if (k == 1) t.to_light = t.n, t.what = "the light straight along the normal";
    if (k == 2) t.to_light = -t.n, t.what = "the light straight behind the surface";
    if (k == 3) {
      t.to_light = glm::normalize(-t.n + 0.3 * t.mirror);
      t.what = "a light behind the surface";
    }
    in.push_back(t);
  }
  return in;
}

std::string show_terms(const LightTerms& t) {
  return "n_dot_l " + show(t.n_dot_l) + ", cos_alpha " + show(t.cos_alpha) + ", diffuse " +
         show(t.diffuse) + ", specular " + show(t.specular);
}
bool same_terms(const LightTerms& a, const LightTerms& b) {
  return close(a.n_dot_l, b.n_dot_l) && close(a.cos_alpha, b.cos_alpha) &&
         close(a.diffuse, b.diffuse) && close(a.specular, b.specular);
}

std::string describe(const TermsInput& t) {
  std::string s = "kd " + show(t.m.kd) + ", ks " + show(t.m.ks) + ", phong " + show(t.m.phong) +
                  ", C " + show(t.c) + ", arriving " + show(t.arriving) + ", n " + show(t.n) +
                  ", mirror " + show(t.mirror) + ", to_light " + show(t.to_light) +
                  " (N.L = " + show(glm::dot(t.n, t.to_light)) + ")";
  return t.what.empty() ? s : s + ": " + t.what;
}

// Blinn's highlight: the normal against the half-way vector H between L and the view direction V.
// In the view ray's frame V = -(incident), and the incident direction is the mirror direction
// reflected back about the normal.
Color blinn_specular(const TermsInput& t) {
  const Vec3 incident = t.mirror - 2.0 * glm::dot(t.n, t.mirror) * t.n;
  const Vec3 h = glm::normalize(t.to_light - incident);
  const double c = std::max(0.0, glm::dot(t.n, h));
  return t.m.ks * t.arriving * std::pow(c, t.m.phong);
}

std::string terms_hint(const TermsInput& t, const LightTerms& mine, const LightTerms& engine) {
  const double n_dot_l = glm::dot(t.n, t.to_light);
  if (n_dot_l <= 0.0 && (mine.diffuse != Color(0.0) || mine.specular != Color(0.0))) {
    return "N.L not clamped: a light behind the surface (N.L <= 0) adds nothing, neither diffuse "
           "nor "
           "specular; unclamped, it takes light away";
  }
  if (n_dot_l <= 0.0 && mine.cos_alpha != 0.0) {
    return "a light behind the surface adds nothing: its cos_alpha counts as 0 too";
  }
  if (!close(mine.n_dot_l, engine.n_dot_l)) {
    return close(mine.n_dot_l, std::max(0.0, n_dot_l))
               ? "n_dot_l is reported as it is (the ray tree shows it, negative for a light "
                 "behind): clamp the "
                 "terms, not the number"
               : "n_dot_l is the dot product of the unit normal and the unit direction to the "
                 "light";
  }
  if (!close(mine.diffuse, engine.diffuse)) {
    if (close(mine.diffuse, t.m.kd * t.arriving * n_dot_l)) {
      return "the diffuse term has the surface's colour: Kd C Ij (N.L)";
    }
    return "the diffuse term is Kd C Ij (N.L), colours multiplied channel by channel";
  }
  if (engine.specular != Color(0.0) && close(mine.specular, engine.specular * t.c) &&
      !close(engine.specular, engine.specular * t.c)) {
    return "the surface colour in the specular term: the highlight is light reflected off the "
           "surface before "
           "it enters the paint, Ks Ij cos^p(alpha), the light's colour, without C";
  }
  if (close(mine.specular, blinn_specular(t), 1e-7) &&
      !close(engine.specular, blinn_specular(t), 1e-7)) {
    return "Blinn instead of Phong: Phong's alpha is the angle between L and the mirror direction "
           "R of the view "
           "ray, cos(alpha) = R.L; Blinn's N.H with the half-way vector gives a wider highlight";
  }
  const double r_dot_l = glm::dot(t.mirror, t.to_light);
  if (r_dot_l < 0.0 && mine.specular != Color(0.0)) {
    return "a negative cos(alpha) counts as 0: the light is more than 90 degrees from the mirror "
           "direction";
  }
  if (close(mine.specular, t.m.ks * t.arriving * std::pow(std::max(0.0, n_dot_l), t.m.phong),
            1e-7)) {
    return "alpha is measured from the mirror direction of the view ray, not from the normal: "
           "cos(alpha) = R.L";
  }
  if (!close(mine.cos_alpha, engine.cos_alpha)) {
    return "cos_alpha is mirror.to_light, clamped at 0 (and 0 for a light behind the surface)";
  }
  return "";
}

SlotVerdict check_light_terms(const PlugIns& yours) {
  const char* slot = "light_terms";
  if (!yours.light_terms) return not_written(slot);
  static const std::vector<TermsInput> inputs = terms_inputs();
  for (const TermsInput& t : inputs) {
    const LightTerms mine = yours.light_terms(t.m, t.c, t.n, t.mirror, t.to_light, t.arriving);
    const LightTerms engine = light_terms(t.m, t.c, t.n, t.mirror, t.to_light, t.arriving);
    if (same_terms(mine, engine)) continue;
    return failed(slot, describe(t), show_terms(mine), show_terms(engine),
                  "diffuse " + difference(mine.diffuse, engine.diffuse) + ", specular " +
                      difference(mine.specular, engine.specular),
                  terms_hint(t, mine, engine));
  }
  return passed(slot, static_cast<int>(inputs.size()));
}

// ---- light_factor ----------------------------------------------------------------------------

struct FactorInput {
  Light light;
  Vec3 point;
  double angle;  // of the point from the cone's axis (-1 when not meaningful)
  std::string what;
};

// A unit vector at `angle` from `axis`.
Vec3 at_angle(const Vec3& axis, double angle, std::mt19937& rng) {
  Vec3 side = glm::cross(axis, random_unit(rng));
  while (glm::length(side) < 1e-3) side = glm::cross(axis, random_unit(rng));
  side = glm::normalize(side);
  return std::cos(angle) * axis + std::sin(angle) * side;
}

// Spots of every width (up to a half-angle of 90 degrees) and points at angles from 0 to 1.6 times
// the cone's, away from its edge by more than a rounding error; an omni light; a point on the
// axis and one at the light itself.
std::vector<FactorInput> factor_inputs() {
  std::mt19937 rng(55);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<FactorInput> in;
  for (int k = 0; k < 6000; ++k) {
    Light l;
    l.type = k % 3 == 0 ? LightType::omni : k % 3 == 1 ? LightType::spot : LightType::spot_falloff;
    l.position = {4.0 * u(rng) - 2.0, 3.0 * u(rng), 4.0 * u(rng) - 2.0};
    l.direction = random_unit(rng);
    l.cone = 0.05 + (M_PI / 2 - 0.05) * u(rng);
    l.intensity = Color(1.0);
    double angle = 1.6 * l.cone * u(rng);
    if (std::abs(angle - l.cone) < 1e-6) continue;
    std::string what;
    if (k < 3) angle = 0.0, what = "a point on the cone's axis";
    const Vec3 point = l.position + (0.5 + 4.0 * u(rng)) * at_angle(l.direction, angle, rng);
    in.push_back({l, point, angle, what});
    if (k < 3) in.push_back({l, l.position, -1.0, "the point is the light's own position"});
  }
  return in;
}

std::string describe(const FactorInput& f) {
  std::string s =
      light_type_name(f.light.type) + std::string(" light at ") + show(f.light.position);
  if (f.light.type != LightType::omni) {
    s += ", direction " + show(f.light.direction) + ", cone " + show(f.light.cone) + " rad (" +
         show(f.light.cone * 180.0 / M_PI) + " degrees)";
  }
  s += ", point " + show(f.point);
  if (f.light.type != LightType::omni && f.angle >= 0.0) {
    s += " (" + show(f.angle * 180.0 / M_PI) + " degrees from the axis)";
  }
  return f.what.empty() ? s : s + ": " + f.what;
}

// A spot's factor by the engine's rule, but with the angle, the cone test and the fall-off given.
double spot_rule(LightType type, double angle, double lim, bool inside) {
  if (!inside) return 0.0;
  return type == LightType::spot ? 1.0 : 1.0 - angle / lim;
}

// The classic mistakes of light_factor, each a factor as a function of the angle a from the axis.
struct FactorMistake {
  const char* hint;
  double (*factor)(LightType type, double a, double lim);
};
const FactorMistake kFactorMistakes[] = {
    {"the spot's cone compared with a cosine: Lim is an angle (radians); compare the angle a with "
     "Lim, or "
     "cos(a) with cos(Lim) (inside the cone means a <= Lim, that is cos(a) >= cos(Lim))",
     [](LightType t, double a, double lim) { return spot_rule(t, a, lim, std::cos(a) >= lim); }},
    {"the spot's cone compared with a cosine: Lim is an angle (radians); compare the angle a with "
     "Lim, or "
     "cos(a) with cos(Lim) (inside the cone means a <= Lim, that is cos(a) >= cos(Lim))",
     [](LightType t, double a, double lim) {
       return spot_rule(t, a, lim, std::cos(a) <= std::cos(lim));
     }},
    {"the angle is between Dir and the direction from the light TO the point (point - position), "
     "not the "
     "other way round",
     [](LightType t, double a, double lim) {
       return spot_rule(t, M_PI - a, lim, M_PI - a <= lim);
     }},
    {"the fall-off runs the wrong way: 1 on the cone's axis, 0 at its edge, 1 - a / Lim",
     [](LightType t, double a, double lim) {
       return t == LightType::spot ? double(a <= lim) : a <= lim ? a / lim : 0.0;
     }},
    {"the fall-off is linear in the angle a, 1 - a / Lim, not in its cosine",
     [](LightType t, double a, double lim) {
       return t == LightType::spot ? double(a <= lim)
              : a <= lim           ? (std::cos(a) - std::cos(lim)) / (1.0 - std::cos(lim))
                                   : 0.0;
     }},
    {"spot and spot_falloff mixed up: a hard spot is 1 everywhere inside its cone, spot_falloff is "
     "1 - a / Lim",
     [](LightType t, double a, double lim) {
       return spot_rule(t == LightType::spot ? LightType::spot_falloff : LightType::spot, a, lim,
                        a <= lim);
     }},
};

// Recognises a mistake by asking the student's function about points of the same light at angles
// from 0 to 1.6 Lim: the mistake must predict every answer.
std::string factor_hint(const FactorInput& f, double (*yours)(const Light&, const Vec3&),
                        double mine) {
  if (f.light.type == LightType::omni) return "an omni light shines everywhere: its factor is 1";
  if (f.angle < 0.0)
    return "a point at the light itself: the factor is 1 (and no division by a length of 0)";
  std::mt19937 rng(56);
  std::vector<std::pair<double, double>> probes = {{f.angle, mine}};  // (angle, your factor)
  for (int k = 0; k <= 32; ++k) {
    const double a = 1.6 * f.light.cone * (k + 0.37) / 32;
    if (std::abs(a - f.light.cone) < 1e-6) continue;
    probes.emplace_back(
        a, yours(f.light, f.light.position + 2.0 * at_angle(f.light.direction, a, rng)));
  }
  for (const FactorMistake& m : kFactorMistakes) {
    bool all = true;
    for (const auto& [a, y] : probes)
      all = all && close(y, m.factor(f.light.type, a, f.light.cone), 1e-6);
    if (all) return m.hint;
  }
  const double engine = spot_factor(f.light, f.point);
  if (engine == 0.0 && mine != 0.0) return "outside the cone (a > Lim) a spot gives nothing";
  return "";
}

SlotVerdict check_light_factor(const PlugIns& yours) {
  const char* slot = "light_factor";
  if (!yours.light_factor) return not_written(slot);
  static const std::vector<FactorInput> inputs = factor_inputs();
  for (const FactorInput& f : inputs) {
    const double mine = yours.light_factor(f.light, f.point);
    const double engine = spot_factor(f.light, f.point);
    // acos instead of atan2 near the axis is 1e-8 off in the angle: close enough.
    if (close(mine, engine, 1e-6)) continue;
    return failed(slot, describe(f), show(mine), show(engine), difference(mine, engine),
                  factor_hint(f, yours.light_factor, mine));
  }
  return passed(slot, static_cast<int>(inputs.size()));
}

// ---- interpolate_normal and interpolate_uv ---------------------------------------------------

struct Barycentric {
  double u, v;
  std::string what;
};

// The corners, the centroid, points on the edges and random points inside the triangle.
std::vector<Barycentric> barycentrics() {
  std::vector<Barycentric> b = {{0.0, 0.0, "corner A"}, {1.0, 0.0, "corner B"},
                                {0.0, 1.0, "corner C"}, {1.0 / 3, 1.0 / 3, "the centroid"},
                                {0.2, 0.7, ""},         {0.5, 0.0, "edge AB"},
                                {0.0, 0.5, "edge AC"}};
  std::mt19937 rng(50);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    double x = u(rng), y = u(rng);
    if (x + y > 1.0) x = 1.0 - x, y = 1.0 - y;
    b.push_back({x, y, ""});
  }
  return b;
}

std::string show_uv(const Barycentric& b) {
  const std::string s = "u = " + show(b.u) + ", v = " + show(b.v);
  return b.what.empty() ? s : s + " (" + b.what + ")";
}

// Corner normals of a smooth mesh: three unit vectors within about 40 degrees of each other.
struct Corners {
  Vec3 na, nb, nc;
  std::string what;
};
std::vector<Corners> normal_corners() {
  std::mt19937 rng(51);
  std::vector<Corners> c;
  for (int k = 0; k < 40; ++k) {
    const Vec3 n = random_unit(rng);
    c.push_back({n, glm::normalize(n + 0.4 * random_unit(rng)),
                 glm::normalize(n + 0.4 * random_unit(rng)), ""});
  }
  const Vec3 z{0.0, 0.0, 1.0};
  c.push_back({z, -z, glm::normalize(Vec3(1.0, 0.0, 1.0)),
               "opposite normals at A and B: their blend at u = 0.5 is 0"});
  return c;
}

Vec3 blend(const Vec3& a, const Vec3& b, const Vec3& c, double u, double v) {
  return (1.0 - u - v) * a + u * b + v * c;
}

std::string normal_hint(const Corners& k, const Barycentric& b, const Vec3& mine,
                        const Vec3& engine) {
  const Vec3 sum = blend(k.na, k.nb, k.nc, b.u, b.v);
  if (std::isnan(mine.x) || std::isnan(mine.y) || std::isnan(mine.z)) {
    return "the blend of the corner normals can be 0 (opposite normals): return (0, 0, 0) then, "
           "instead of "
           "dividing by a length of 0";
  }
  if (close(mine, sum) && glm::length(sum) > 0.0) {
    return "an unnormalised direction: the blend of unit normals is shorter than 1 inside the "
           "triangle; divide "
           "it by its length";
  }
  const auto matches = [&](const Vec3& s) {
    const double len = glm::length(s);
    return len > 0.0 && (close(mine, s / len) || close(mine, s));
  };
  if (matches(blend(k.na, k.nc, k.nb, b.u, b.v))) {
    return "u and v swapped: the point is (1 - u - v) A + u B + v C, so u weighs B's normal and v "
           "weighs C's";
  }
  if (matches(b.u * k.na + b.v * k.nb + (1.0 - b.u - b.v) * k.nc) ||
      matches(b.v * k.na + (1.0 - b.u - b.v) * k.nb + b.u * k.nc)) {
    return "the weights on the wrong corners: 1 - u - v weighs A, u weighs B, v weighs C";
  }
  (void)engine;
  return "";
}

SlotVerdict check_interpolate_normal(const PlugIns& yours) {
  const char* slot = "interpolate_normal";
  if (!yours.interpolate_normal) return not_written(slot);
  static const std::vector<Corners> corners = normal_corners();
  static const std::vector<Barycentric> points = barycentrics();
  int count = 0;
  for (const Corners& k : corners) {
    std::vector<Barycentric> at = points;
    if (!k.what.empty()) at = {{0.5, 0.0, "edge AB, half way"}};
    for (const Barycentric& b : at) {
      ++count;
      const Vec3 mine = yours.interpolate_normal(k.na, k.nb, k.nc, b.u, b.v);
      const Vec3 engine = interpolate_normal(k.na, k.nb, k.nc, b.u, b.v);
      if (close(mine, engine)) continue;
      std::string input =
          "na " + show(k.na) + ", nb " + show(k.nb) + ", nc " + show(k.nc) + ", " + show_uv(b);
      if (!k.what.empty()) input += ": " + k.what;
      return failed(slot, input, show(mine) + " (length " + show(glm::length(mine)) + ")",
                    show(engine), difference(mine, engine), normal_hint(k, b, mine, engine));
    }
  }
  return passed(slot, count);
}

std::string uv_hint(const Vec2& ta, const Vec2& tb, const Vec2& tc, const Barycentric& b,
                    const Vec2& mine) {
  const auto blend2 = [](const Vec2& a, const Vec2& p, const Vec2& q, double u, double v) {
    return (1.0 - u - v) * a + u * p + v * q;
  };
  if (close(mine, blend2(ta, tc, tb, b.u, b.v))) {
    return "u and v swapped: the point is (1 - u - v) A + u B + v C, so u weighs B's coordinates "
           "and v C's";
  }
  const Vec2 right = blend2(ta, tb, tc, b.u, b.v);
  if (glm::length(right) > 0.0 && close(mine, right / glm::length(right))) {
    return "texture coordinates are not directions: blend them, and do not normalise";
  }
  if (close(mine, b.u * ta + b.v * tb + (1.0 - b.u - b.v) * tc) ||
      close(mine, b.v * ta + (1.0 - b.u - b.v) * tb + b.u * tc)) {
    return "the weights on the wrong corners: 1 - u - v weighs A, u weighs B, v weighs C";
  }
  return "";
}

SlotVerdict check_interpolate_uv(const PlugIns& yours) {
  const char* slot = "interpolate_uv";
  if (!yours.interpolate_uv) return not_written(slot);
  static const std::vector<Barycentric> points = barycentrics();
  // The floor of lesson 5's scene (coordinates 0 to 20), a unit square's corners, and random ones.
  std::vector<std::array<Vec2, 3>> corners = {{Vec2(0, 0), Vec2(20, 0), Vec2(20, 20)},
                                              {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}};
  std::mt19937 rng(52);
  std::uniform_real_distribution<double> u(-2.0, 3.0);
  for (int k = 0; k < 20; ++k)
    corners.push_back({Vec2(u(rng), u(rng)), Vec2(u(rng), u(rng)), Vec2(u(rng), u(rng))});
  int count = 0;
  for (const auto& [ta, tb, tc] : corners) {
    for (const Barycentric& b : points) {
      ++count;
      const Vec2 mine = yours.interpolate_uv(ta, tb, tc, b.u, b.v);
      const Vec2 engine = interpolate_uv(ta, tb, tc, b.u, b.v);
      if (close(mine, engine)) continue;
      return failed(slot,
                    "ta " + show(ta) + ", tb " + show(tb) + ", tc " + show(tc) + ", " + show_uv(b),
                    show(mine), show(engine), show(mine - engine), uv_hint(ta, tb, tc, b, mine));
    }
  }
  return passed(slot, count);
}

// ---- nearest_texel ---------------------------------------------------------------------------

std::string show_texel(const std::pair<int, int>& t) {
  return "column " + std::to_string(t.first) + ", row " + std::to_string(t.second);
}

std::string texel_hint(int w, int h, const Vec2& uv, const std::pair<int, int>& mine,
                       const std::pair<int, int>& engine) {
  const double s = uv.x - std::floor(uv.x), t = uv.y - std::floor(uv.y);
  const int up_row = std::min(h - 1, static_cast<int>(t * h));
  if (mine.first == engine.first && mine.second == up_row && up_row != engine.second) {
    return "v not flipped: v runs bottom to top, but row 0 is the image's top row, so the row "
           "comes from 1 - v";
  }
  const auto rounded = [](double x, int n) { return static_cast<int>(std::lround(x * n)); };
  const int rx = rounded(s, w), ry = rounded(1.0 - t, h);
  if ((mine.first == rx || mine.first == rx % w || mine.first == std::min(rx, w - 1)) &&
      (mine.second == ry || mine.second == ry % h || mine.second == std::min(ry, h - 1)) &&
      mine != engine) {
    return "rounding instead of floor: texel k covers [k, k + 1) of the scaled coordinate, so the "
           "texel whose "
           "centre is nearest is floor(s * width), not round(s * width)";
  }
  if (mine.first < 0 || mine.second < 0 || mine.first >= w || mine.second >= h) {
    return uv.x < 0.0 || uv.y < 0.0 || uv.x >= 1.0 || uv.y >= 1.0
               ? "outside the image: the texture repeats, so take the fractional parts of u and v "
                 "first (u - floor(u), "
                 "also for negative u)"
               : "outside the image: the point at the edge (s * width = width) is the last texel";
  }
  if ((uv.x < 0.0 || uv.x >= 1.0 || uv.y < 0.0 || uv.y >= 1.0)) {
    return "the texture repeats: u - floor(u) (not fmod, which keeps the sign of a negative u, and "
           "not a clamp)";
  }
  return "";
}

// A point exactly on the edge between two texels (0.1 of a 480-row image is row 48.000...) is as
// near to the centre on either side: either answer is right there.
bool on_texel_edge(int w, int h, const Vec2& uv, const std::pair<int, int>& mine,
                   const std::pair<int, int>& engine) {
  const auto near_edge = [](double x) {
    return std::abs(x - std::round(x)) < 1e-9 * std::max(1.0, std::abs(x));
  };
  const auto neighbour = [](int a, int b, int n) {
    return a == b || std::abs(a - b) == 1 || std::abs(a - b) == n - 1;
  };
  const double s = (uv.x - std::floor(uv.x)) * w, t = (1.0 - (uv.y - std::floor(uv.y))) * h;
  const bool x_ok =
      mine.first == engine.first || (near_edge(s) && neighbour(mine.first, engine.first, w));
  const bool y_ok =
      mine.second == engine.second || (near_edge(t) && neighbour(mine.second, engine.second, h));
  return x_ok && y_ok && mine.first >= 0 && mine.first < w && mine.second >= 0 && mine.second < h;
}

SlotVerdict check_nearest_texel(const PlugIns& yours) {
  const char* slot = "nearest_texel";
  if (!yours.nearest_texel) return not_written(slot);
  std::vector<std::pair<int, int>> sizes = {{512, 512}, {4, 2}, {7, 3}, {1, 1}, {640, 480}};
  std::vector<Vec2> uvs = {Vec2(0.1, 0.1), Vec2(0.9, 0.2), Vec2(0.3, 0.8),   Vec2(0.0, 0.3),
                           Vec2(0.6, 0.0), Vec2(1.0, 0.3), Vec2(-0.25, 0.3), Vec2(2.6, -1.3)};
  std::mt19937 rng(53);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 400; ++k) uvs.emplace_back(u(rng), u(rng));
  int count = 0;
  for (const auto& [w, h] : sizes) {
    for (const Vec2& uv : uvs) {
      ++count;
      const auto mine = yours.nearest_texel(w, h, uv);
      const auto engine = nearest_texel_of(w, h, uv);
      if (mine == engine || on_texel_edge(w, h, uv, mine, engine)) continue;
      return failed(slot,
                    "an image of " + std::to_string(w) + " x " + std::to_string(h) +
                        " texels, uv " + show(uv),
                    show_texel(mine), show_texel(engine), "", texel_hint(w, h, uv, mine, engine));
    }
  }
  return passed(slot, count);
}

}  // namespace

std::vector<SlotVerdict> check_lesson_05(const PlugIns& yours) {
  return {check_light_terms(yours), check_light_factor(yours), check_interpolate_normal(yours),
          check_interpolate_uv(yours), check_nearest_texel(yours)};
}

}  // namespace raystep::student
