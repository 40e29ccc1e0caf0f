// Lesson 4's checks: refract (Snell's law and total internal reflection), fresnel (the exact
// unpolarised reflectance), split_part (the two transparency models and the metal rule) and
// attenuation (absorption in a medium). Each compares the student's function with the engine's
// on landmarks (normal incidence, grazing, the critical angle, index 1 to 1, a metal of index
// 20000) and on random inputs, and names a classic mistake when the wrong answer has its
// signature (lessons/04-refraction/README.md, section 2).
#include <cmath>
#include <random>

#include "optics/attenuation.hpp"
#include "optics/fresnel.hpp"
#include "optics/refract.hpp"
#include "optics/transparency.hpp"
#include "student/check.hpp"

namespace raystep::student {

namespace {

constexpr double kDegree = M_PI / 180.0;

// The pairs of indices every check crosses, in both directions: air, water, glass, diamond, the
// same index on both sides, and a metal.
struct Indices {
  double n1, n2;
};
const std::vector<Indices>& index_pairs() {
  static const std::vector<Indices> pairs = {{1.0, 1.5},  {1.5, 1.0},  {1.0, 1.33},   {1.33, 1.0},
                                             {1.0, 2.42}, {2.42, 1.0}, {1.5, 1.33},   {1.33, 1.5},
                                             {1.0, 1.0},  {1.5, 1.5},  {1.0, 20000.0}};
  return pairs;
}

std::string show_indices(double n1, double n2) { return "n1 = " + show(n1) + ", n2 = " + show(n2); }

// ---- refract ---------------------------------------------------------------------------------

struct RefractInput {
  Vec3 incident, normal;
  double n1, n2;
  std::string what;  // a landmark's name, or "" for a random input
};

// The unit normal on the incident side of I = (0, 0, 1) (as the engine calls refract, in the ray's
// frame) that makes the angle `angle` with -I, turned by `turn` about the Z axis.
Vec3 normal_at_angle(double angle, double turn) {
  return {std::sin(angle) * std::cos(turn), std::sin(angle) * std::sin(turn), -std::cos(angle)};
}

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    if (glm::length(v) > 1e-3) return glm::normalize(v);
  }
}

std::vector<RefractInput> refract_inputs() {
  std::vector<RefractInput> in;
  const Vec3 i{0.0, 0.0, 1.0};
  // Landmarks first: head on, 30 and 60 degrees, grazing, around glass's critical angle.
  const double critical = std::asin(1.0 / 1.5);
  in.push_back({i, {0.0, 0.0, -1.0}, 1.0, 1.5, "normal incidence, air into glass"});
  in.push_back({i, {0.0, 0.0, -1.0}, 1.5, 1.0, "normal incidence, glass into air"});
  in.push_back({i, normal_at_angle(30 * kDegree, 0.3), 1.0, 1.5, "30 degrees, air into glass"});
  in.push_back({i, normal_at_angle(30 * kDegree, 0.3), 1.5, 1.0, "30 degrees, glass into air"});
  in.push_back({i, normal_at_angle(60 * kDegree, 1.1), 1.0, 1.5, "60 degrees, air into glass"});
  in.push_back({i, normal_at_angle(60 * kDegree, 1.1), 1.5, 1.0,
                "60 degrees, glass into air, beyond the critical angle of 41.8 degrees"});
  in.push_back({i, normal_at_angle(89.9 * kDegree, 2.0), 1.0, 1.5,
                "grazing (89.9 degrees), air into glass"});
  in.push_back({i, normal_at_angle(critical - 1e-6, 0.7), 1.5, 1.0,
                "just below the critical angle, glass into air"});
  in.push_back({i, normal_at_angle(critical + 1e-6, 0.7), 1.5, 1.0,
                "just beyond the critical angle, glass into air"});
  in.push_back(
      {i, normal_at_angle(40 * kDegree, 0.5), 1.0, 1.0, "index 1 to 1 (no boundary at all)"});
  in.push_back(
      {i, normal_at_angle(40 * kDegree, 0.5), 1.0, 20000.0, "into a metal of index 20000"});
  // Sweeps of the angle for each pair of indices, in the ray frame as the engine calls it.
  for (const Indices& p : index_pairs())
    for (int k = 0; k < 90; ++k)
      in.push_back({i, normal_at_angle(k * kDegree, 0.37 * k), p.n1, p.n2, ""});
  // Random incident directions and normals anywhere, the normal on the incident side.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> index(1.0, 2.5);
  for (int k = 0; k < 5000; ++k) {
    const Vec3 d = random_unit(rng);
    Vec3 n = random_unit(rng);
    if (glm::dot(n, d) > 0.0) n = -n;
    if (glm::dot(n, d) == 0.0) continue;
    in.push_back({d, n, index(rng), index(rng), ""});
  }
  return in;
}

std::string describe(const RefractInput& in) {
  std::string s = "incident " + show(in.incident) + ", normal " + show(in.normal) + ", " +
                  show_indices(in.n1, in.n2);
  const double angle =
      std::acos(std::clamp(-glm::dot(in.normal, in.incident), -1.0, 1.0)) / kDegree;
  s += " (angle of incidence " + show(angle) + " degrees)";
  return in.what.empty() ? s : s + ": " + in.what;
}

std::string show_refraction(const std::optional<Refraction>& r) {
  if (!r) return "no refracted ray (std::nullopt)";
  return "direction " + show(r->direction) + ", cos_incident " + show(r->cos_incident) +
         ", cos_transmitted " + show(r->cos_transmitted);
}

bool same_refraction(const std::optional<Refraction>& a, const std::optional<Refraction>& b,
                     double tolerance = 1e-9) {
  if (!a || !b) return !a && !b;
  return student::close(a->direction, b->direction, tolerance) &&
         student::close(a->cos_incident, b->cos_incident, tolerance) &&
         student::close(a->cos_transmitted, b->cos_transmitted, tolerance);
}

bool same_direction(const std::optional<Refraction>& a, const Vec3& d) {
  return a && student::close(a->direction, d, 1e-7);
}

bool has_nan(const Refraction& r) {
  return std::isnan(r.direction.x) || std::isnan(r.direction.y) || std::isnan(r.direction.z) ||
         std::isnan(r.cos_transmitted);
}

// The hint for a wrong refraction, by the signature of the classic mistakes.
std::string refract_hint(const RefractInput& in, const std::optional<Refraction>& mine,
                         const std::optional<Refraction>& engine) {
  const auto swapped = refract(in.incident, in.normal, in.n2, in.n1);
  if (same_refraction(mine, swapped, 1e-7) ||
      (mine && swapped && same_direction(mine, swapped->direction))) {
    return "swapped indices: eta = n1 / n2, the index before the surface over the index beyond it "
           "(n1 sin a1 = n2 sin a2); with n2 / n1 light bends the wrong way, and air into glass "
           "finds a "
           "total internal reflection that does not exist";
  }
  if (mine && !engine) {
    if (has_nan(*mine)) {
      return "no total-internal-reflection branch: beyond the critical angle eta^2 (1 - cos1^2) > "
             "1, the square "
             "root of 1 - sin2^2 is NaN, and there is no refracted ray: return std::nullopt";
    }
    return "no total-internal-reflection branch: here eta^2 (1 - cos1^2) > 1, sin a2 would exceed "
           "1, and no "
           "light gets through: return std::nullopt (the engine reflects everything instead)";
  }
  if (!mine && engine) {
    return "a total internal reflection that does not exist: it happens only when eta^2 (1 - "
           "cos1^2) > 1, "
           "which needs n1 > n2 and an angle beyond asin(n2 / n1)";
  }
  if (!mine || !engine) return "";
  const double eta = in.n1 / in.n2;
  const double cos1 = engine->cos_incident, cos2 = engine->cos_transmitted;
  const Vec3 plus = eta * in.incident + (eta * cos1 + cos2) * in.normal;
  const Vec3 cos1_sign = eta * in.incident + (-eta * cos1 - cos2) * in.normal;
  const Vec3 wrong_normal = eta * in.incident + (eta * cos1 - cos2) * -in.normal;
  if (same_direction(mine, plus) || same_direction(mine, cos1_sign) ||
      same_direction(mine, wrong_normal) || same_direction(mine, glm::normalize(plus)) ||
      same_direction(mine, glm::normalize(cos1_sign))) {
    return "the sign of the normal term: with N on the incident side, cos1 = -N.I > 0, and "
           "T = eta I + (eta cos1 - cos2) N; the transmitted ray goes on beyond the surface (T.N < "
           "0)";
  }
  const double len = glm::length(mine->direction);
  if (std::isfinite(len) && len > 0.0 && std::abs(len - 1.0) > 1e-9 &&
      student::close(mine->direction / len, engine->direction, 1e-7)) {
    return "an unnormalised direction: T must be of unit length";
  }
  if (student::close(mine->direction, engine->direction, 1e-7)) {
    if (student::close(mine->cos_incident, -engine->cos_incident)) {
      return "cos_incident has the wrong sign: the normal faces the incident side, so cos1 = -N.I "
             "is positive";
    }
    if (!student::close(mine->cos_incident, engine->cos_incident)) {
      return "the direction is right but cos_incident is not: it is the cosine of the angle "
             "between -I and N";
    }
    return "the direction is right but cos_transmitted is not: it is cos a2 = sqrt(1 - sin2^2), in "
           "[0, 1]";
  }
  return "";
}

SlotVerdict check_refract(const PlugIns& yours) {
  const char* slot = "refract";
  if (!yours.refract) return not_written(slot);
  static const std::vector<RefractInput> inputs = refract_inputs();
  int count = 0;
  for (const RefractInput& in : inputs) {
    ++count;
    const auto mine = yours.refract(in.incident, in.normal, in.n1, in.n2);
    const auto engine = refract(in.incident, in.normal, in.n1, in.n2);
    if (same_refraction(mine, engine)) continue;
    std::string diff;
    if (mine && engine) diff = "direction " + difference(mine->direction, engine->direction);
    return failed(slot, describe(in), show_refraction(mine), show_refraction(engine), diff,
                  refract_hint(in, mine, engine));
  }
  // Exactly at the critical angle sin a2 = 1: a refracted ray along the surface, or none. Both are
  // right (rounding decides); what must not come out is NaN.
  const Vec3 at_critical = normal_at_angle(std::asin(1.0 / 1.5), 0.0);
  const auto mine = yours.refract({0.0, 0.0, 1.0}, at_critical, 1.5, 1.0);
  if (mine && has_nan(*mine)) {
    return failed(slot,
                  describe(RefractInput{
                      {0.0, 0.0, 1.0}, at_critical, 1.5, 1.0, "exactly the critical angle"}),
                  show_refraction(mine),
                  show_refraction(refract({0.0, 0.0, 1.0}, at_critical, 1.5, 1.0)), "",
                  "at the critical angle 1 - sin2^2 is 0 or a rounding error below it: take no "
                  "square root of a "
                  "negative number (total internal reflection: std::nullopt)");
  }
  return passed(slot, count + 1);
}

// ---- fresnel ---------------------------------------------------------------------------------

struct FresnelInput {
  double n1, n2, cos1, cos2;
  std::string what;
};

// Inputs as the engine makes them: cos1 and cos2 from a refraction (no total reflection).
std::vector<FresnelInput> fresnel_inputs() {
  std::vector<FresnelInput> in;
  const auto add = [&](double n1, double n2, double angle, const std::string& what) {
    const auto t = refract({0.0, 0.0, 1.0}, normal_at_angle(angle, 0.0), n1, n2);
    if (t) in.push_back({n1, n2, t->cos_incident, t->cos_transmitted, what});
  };
  add(1.0, 1.5, 0.0, "normal incidence, air into glass (4 %)");
  add(1.5, 1.0, 0.0, "normal incidence, glass into air");
  add(1.0, 1.5, 45 * kDegree, "45 degrees, air into glass");
  add(1.5, 1.0, 30 * kDegree, "30 degrees, glass into air");
  add(1.0, 1.5, 89.9 * kDegree, "grazing (89.9 degrees), air into glass");
  add(1.0, 1.0, 30 * kDegree, "index 1 to 1: nothing to reflect");
  add(1.5, 1.0, std::asin(1.0 / 1.5) - 1e-6, "just below the critical angle, glass into air");
  add(1.0, 20000.0, 30 * kDegree, "into an index of 20000");
  for (const Indices& p : index_pairs())
    for (int k = 0; k < 90; ++k) add(p.n1, p.n2, k * kDegree, "");
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> index(1.0, 2.5), angle(0.0, M_PI / 2);
  for (int k = 0; k < 5000; ++k) add(index(rng), index(rng), angle(rng), "");
  return in;
}

std::string describe(const FresnelInput& in) {
  std::string s = show_indices(in.n1, in.n2) + ", cos1 = " + show(in.cos1) +
                  ", cos2 = " + show(in.cos2) +
                  " (a1 = " + show(std::acos(std::min(1.0, in.cos1)) / kDegree) + " degrees)";
  return in.what.empty() ? s : s + ": " + in.what;
}

std::string fresnel_hint(const FresnelInput& in, double mine, double engine) {
  const double rs = (in.n1 * in.cos1 - in.n2 * in.cos2) / (in.n1 * in.cos1 + in.n2 * in.cos2);
  const double rp = (in.n1 * in.cos2 - in.n2 * in.cos1) / (in.n1 * in.cos2 + in.n2 * in.cos1);
  if (std::isnan(mine)) {
    return in.cos1 == 1.0
               ? "the angle form of F is 0/0 at normal incidence (a1 = a2 = 0): use the cosine "
                 "form "
                 "of the two terms, rs and rp, which is defined everywhere"
               : "F is NaN: a 0/0 somewhere (the angle form fails at normal incidence and with "
                 "n1 = n2); the cosine form is defined everywhere";
  }
  if (close(mine, 2.0 * engine)) {
    return "the s and p terms not averaged: unpolarised light is half s- and half p-polarised, so "
           "F = (rs^2 + rp^2) / 2";
  }
  if (close(mine, rs * rs) || close(mine, rp * rp)) {
    return "one polarisation only: F averages the s term rs^2 and the p term rp^2";
  }
  if (close(mine, 0.5 * (rs + rp)) || close(mine, 0.5 * (std::abs(rs) + std::abs(rp)))) {
    return "the amplitudes not squared: the reflected share of the energy is the square of rs and "
           "rp";
  }
  if (close(mine, fresnel_unpolarised(in.n2, in.n1, in.cos1, in.cos2))) {
    return "which index goes with which cosine: rs = (n1 cos1 - n2 cos2) / (n1 cos1 + n2 cos2), "
           "rp = (n1 cos2 - n2 cos1) / (n1 cos2 + n2 cos1)";
  }
  if (close(mine, 1.0 - engine)) return "1 - F is what is transmitted; F is the reflected share";
  return "";
}

SlotVerdict check_fresnel(const PlugIns& yours) {
  const char* slot = "fresnel";
  if (!yours.fresnel) return not_written(slot);
  static const std::vector<FresnelInput> inputs = fresnel_inputs();
  for (const FresnelInput& in : inputs) {
    const double mine = yours.fresnel(in.n1, in.n2, in.cos1, in.cos2);
    const double engine = fresnel_unpolarised(in.n1, in.n2, in.cos1, in.cos2);
    if (close(mine, engine)) continue;
    return failed(slot, describe(in), "F = " + show(mine), "F = " + show(engine),
                  difference(mine, engine), fresnel_hint(in, mine, engine));
  }
  return passed(slot, static_cast<int>(inputs.size()));
}

// ---- split_part ------------------------------------------------------------------------------

struct SplitInput {
  TransparencyModel model;
  Material m;
  double n2;
  bool tir;
  double fresnel;
};

Material material(double ka, double kd, double ks, double kr, double kt) {
  Material m;
  m.ka = ka;
  m.kd = kd;
  m.ks = ks;
  m.kr = kr;
  m.kt = kt;
  return m;
}

// Inputs as the engine makes them: total internal reflection and F only where they mean something
// (the refraction model, a material that passes light on, no metal), F = 0 elsewhere.
std::vector<SplitInput> split_inputs() {
  std::vector<SplitInput> in;
  const auto add = [&](TransparencyModel model, const Material& m, double n2, bool tir, double f) {
    const bool meaningful =
        model == TransparencyModel::refraction && m.part() > 0.0 && n2 <= kMetalIndex;
    in.push_back({model, m, n2, meaningful && tir, meaningful && !tir ? f : 0.0});
  };
  const Material glass = material(0.0, 0.05, 0.05, 0.1, 0.85);
  const Material chrome = material(0.0, 0.1, 0.1, 0.8, 0.0);
  const Material opaque = material(0.1, 0.7, 0.2, 0.0, 0.0);  // Part rounds to 0
  for (const TransparencyModel model : {TransparencyModel::refraction, TransparencyModel::simple}) {
    add(model, glass, 1.5, false, 0.04);
    add(model, glass, 1.0, true, 0.0);
    add(model, chrome, 20000.0, false, 0.0);
    add(model, glass, 20000.0, false, 0.0);
    add(model, glass, kMetalIndex, false, 0.3);  // exactly 10000: not above it, no metal
    add(model, opaque, 1.5, false, 0.2);
    add(model, material(0.3, 0.5, 0.4, 0.2, 0.1), 1.5, false, 0.2);  // Ka + Kd + Ks > 1
  }
  std::mt19937 rng(404);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double indices[] = {1.0, 1.33, 1.5, 2.42, 20000.0, 1e6};
  for (int k = 0; k < 4000; ++k) {
    const double ka = 0.3 * u(rng), kd = (1.0 - ka) * u(rng), ks = (1.0 - ka - kd) * u(rng);
    const Material m = material(ka, kd, ks, u(rng), u(rng));
    const auto model = k % 3 == 0 ? TransparencyModel::simple : TransparencyModel::refraction;
    add(model, m, indices[k % 6], k % 5 == 0, u(rng));
  }
  return in;
}

std::string show_split(const PartSplit& s) {
  return "part " + show(s.part) + ", kr " + show(s.kr) + ", kt " + show(s.kt) + ", metal " +
         show(s.metal);
}
bool same_split(const PartSplit& a, const PartSplit& b) {
  return student::close(a.part, b.part) && student::close(a.kr, b.kr) &&
         student::close(a.kt, b.kt) && a.metal == b.metal;
}

std::string describe(const SplitInput& in) {
  return std::string(in.model == TransparencyModel::simple ? "model simple" : "model refraction") +
         ", material ka " + show(in.m.ka) + " kd " + show(in.m.kd) + " ks " + show(in.m.ks) +
         " kr " + show(in.m.kr) + " kt " + show(in.m.kt) + " (Part " + show(in.m.part()) +
         "), n2 = " + show(in.n2) + ", total_internal_reflection " + show(in.tir) + ", fresnel " +
         show(in.fresnel);
}

std::string split_hint(const SplitInput& in, const PartSplit& mine, const PartSplit& engine) {
  if (in.model == TransparencyModel::simple) {
    if (student::close(mine.kr, in.m.kr) && student::close(mine.kt, in.m.kt)) {
      return "the simple model has no Part: part is 0 there, and no metal rule";
    }
    return "the simple model takes the material's own coefficients: kr = m.kr, kt = m.kt (no Part, "
           "no Fresnel)";
  }
  if (engine.metal && !mine.metal) {
    if (student::close(mine.kr, engine.kr) && student::close(mine.kt, 0.0)) {
      return "the metal rule decided this split (n2 above kMetalIndex): say so, metal = true";
    }
    return "the metal rule missing: beyond a surface of index above 10000 (kMetalIndex) no light "
           "passes: "
           "reflection only, Kr = Part, Kt = 0, metal = true";
  }
  if (student::close(mine.kr, engine.kt) && student::close(mine.kt, engine.kr) &&
      !student::close(mine.kr, mine.kt)) {
    return "kr and kt swapped: F is the reflected share, so Kr = Part F and Kt = Part (1 - F)";
  }
  if (mine.metal && !engine.metal) {
    return in.n2 == kMetalIndex
               ? "the metal rule is for an index ABOVE 10000: n2 > kMetalIndex, not >="
               : "metal only when n2 is above kMetalIndex";
  }
  if (!student::close(mine.part, engine.part)) {
    return engine.part == 0.0 && in.m.part() == 0.0 && mine.part < 0.0
               ? "Part = 1 - Kd - Ks - Ka is clamped at 0: a material that spends more than "
                 "everything on its "
                 "local terms passes nothing on"
               : "part is m.part(), clamped at 0, in the refraction model";
  }
  if (in.tir && mine.kt != 0.0) {
    return "total internal reflection ignored: when no light gets through, the whole Part is "
           "reflected, Kr = Part, "
           "Kt = 0";
  }
  if (engine.part == 0.0 && (mine.kr != 0.0 || mine.kt != 0.0)) {
    return "with Part = 0 the surface sends no secondary rays: kr = kt = 0";
  }
  return "";
}

SlotVerdict check_split_part(const PlugIns& yours) {
  const char* slot = "split_part";
  if (!yours.split_part) return not_written(slot);
  static const std::vector<SplitInput> inputs = split_inputs();
  for (const SplitInput& in : inputs) {
    const PartSplit mine = yours.split_part(in.model, in.m, in.n2, in.tir, in.fresnel);
    const PartSplit engine = split_part(in.model, in.m, in.n2, in.tir, in.fresnel);
    if (same_split(mine, engine)) continue;
    return failed(slot, describe(in), show_split(mine), show_split(engine),
                  "kr " + difference(mine.kr, engine.kr) + ", kt " + difference(mine.kt, engine.kt),
                  split_hint(in, mine, engine));
  }
  return passed(slot, static_cast<int>(inputs.size()));
}

// ---- attenuation -----------------------------------------------------------------------------

std::string attenuation_hint(double delta, double d, double mine) {
  if (close(mine, std::exp(delta * d))) {
    return "exp(+delta d): absorption takes light away, so the share left is exp(-delta d), below "
           "1";
  }
  if (close(mine, std::max(0.0, 1.0 - delta * d)) || close(mine, 1.0 - delta * d)) {
    return "1 - delta d is only the start of exp(-delta d) for a short path; the Beer-Lambert law "
           "is exponential";
  }
  if (close(mine, std::exp(-delta / d)) || close(mine, std::exp(-d / delta))) {
    return "the exponent is the product -delta d: every unit of path takes the same share";
  }
  return "";
}

SlotVerdict check_attenuation(const PlugIns& yours) {
  const char* slot = "attenuation";
  if (!yours.attenuation) return not_written(slot);
  std::vector<std::pair<double, double>> inputs = {
      {0.3, 0.1}, {0.3, 1.0}, {0.0, 2.0}, {1.0, 0.0}, {2.5, 3.7}};
  std::mt19937 rng(40);
  std::uniform_real_distribution<double> delta(0.0, 3.0), distance(0.0, 10.0);
  for (int k = 0; k < 1000; ++k) inputs.emplace_back(delta(rng), distance(rng));
  for (const auto& [d, t] : inputs) {
    const double mine = yours.attenuation(d, t);
    const double engine = medium_attenuation(d, t);
    if (close(mine, engine)) continue;
    return failed(slot, "delta = " + show(d) + ", distance = " + show(t), show(mine), show(engine),
                  difference(mine, engine), attenuation_hint(d, t, mine));
  }
  return passed(slot, static_cast<int>(inputs.size()));
}

}  // namespace

std::vector<SlotVerdict> check_lesson_04(const PlugIns& yours) {
  return {check_refract(yours), check_fresnel(yours), check_split_part(yours),
          check_attenuation(yours)};
}

}  // namespace raystep::student
