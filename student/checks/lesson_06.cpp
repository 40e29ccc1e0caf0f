// Lesson 6's checks: surface_transmission (what one crossing of a surface lets through) and
// combine_crossings (what the whole feeler lets through, one crossing per surface).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "optics/fresnel.hpp"
#include "optics/transparency.hpp"
#include "scene/scene.hpp"
#include "student/check.hpp"

namespace raystep::student {

namespace {

// --- surface_transmission ---------------------------------------------------------------------

struct Surface {
  std::string name;
  Material material;
  double index = 1.5;
};

// The glass of lesson 6's scene, its red crate, a metal, a denser glass, and a surface with
// Kt but no Part (transparent in the simple model only).
std::vector<Surface> surfaces() {
  std::vector<Surface> out;
  const Scene& scene = lesson_scene(6);
  for (const Object& o : scene.objects) {
    const Material& m = scene.materials[scene.triangles[o.first_triangle].material];
    out.push_back({"lesson 6's " + o.name + " (" + m.name + ")", m, o.refraction_index});
  }
  Material metal;
  metal.name = "metal";
  metal.ka = 0.0, metal.kd = 0.1, metal.ks = 0.1, metal.kt = 0.5;
  out.push_back({"a metal (index 20000, Part 0.8)", metal, 20000.0});
  Material dense = metal;
  dense.name = "dense glass";
  out.push_back({"a dense glass (index 2.4, Part 0.8, Kt 0.5)", dense, 2.4});
  Material painted;
  painted.ka = 0.2, painted.kd = 0.6, painted.ks = 0.2, painted.kt = 0.3;
  out.push_back({"a surface with Kt 0.3 and Part 0", painted, 1.5});
  return out;
}

// What one crossing lets through by Snell's law and Fresnel from `normal` as given, not
// flipped: the classic mistake at a surface the feeler leaves.
double unflipped_share(const Material& m, double index, const Vec3& normal, const Vec3& direction) {
  const auto t = refract(direction, normal, 1.0, index);
  if (!t) return 0.0;
  return m.part() * (1.0 - fresnel_unpolarised(1.0, index, t->cos_incident, t->cos_transmitted));
}

std::string transmission_hint(TransparencyModel model, const Surface& s, const Vec3& n,
                              const Vec3& d, double mine, double engine) {
  const Material& m = s.material;
  const TransparencyModel other = model == TransparencyModel::simple ? TransparencyModel::refraction
                                                                     : TransparencyModel::simple;
  if (model == TransparencyModel::simple) {
    if (close(mine, surface_transmission(other, m, s.index, n, d)))
      return "the simple model lets through Kt, the material's own number: Part (1 - F) is the "
             "refraction model's";
    return "in the simple transparency model one crossing lets through Kt, whatever the angle";
  }
  if (engine == 0.0 && s.index > kMetalIndex)
    return "a metal (index above 10000) reflects only: it stops the light";
  if (engine == 0.0 && m.part() <= 0.0)
    return "in the refraction model a surface with Part = 0 is opaque, whatever its Kt";
  if (close(mine, m.kt))
    return "Kt is the simple model's; the refraction model lets through Part (1 - F)";
  if (close(mine, m.part()))
    return "Part alone: Fresnel reflects F of what crosses, so the share is Part (1 - F)";
  if (m.part() > 0.0 && engine > 0.0) {
    const double one_minus_f = engine / m.part();
    if (close(mine, one_minus_f))
      return "1 - F alone: the material keeps its own share too, Part (1 - F)";
    if (close(mine, m.part() * (1.0 - one_minus_f)))
      return "F is the share Fresnel reflects; the feeler carries what is transmitted, Part (1 - "
             "F)";
  }
  if (glm::dot(d, n) > 0.0 && close(mine, unflipped_share(m, s.index, n, d)))
    return "the normal not flipped: the feeler is leaving the object here (direction . normal > "
           "0), and Snell's "
           "law needs the normal on the side the feeler comes from, -normal (facing the wrong side "
           "before Snell)";
  return "";
}

// Unit vectors spread over the sphere, from a fixed seed (the same inputs every run).
std::vector<Vec3> directions(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Vec3> out;
  while (static_cast<int>(out.size()) < count) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    if (glm::length(v) > 1e-3) out.push_back(glm::normalize(v));
  }
  return out;
}

SlotVerdict check_surface_transmission(const PlugIns& yours) {
  const char* slot = "surface_transmission";
  if (!yours.surface_transmission) return not_written(slot);
  std::vector<std::pair<Vec3, Vec3>> cases;  // (face normal, feeler direction)
  // Special ones first: head on through both orientations, and grazing.
  cases.push_back({{0, 1, 0}, {0, -1, 0}});
  cases.push_back({{0, 1, 0}, {0, 1, 0}});
  cases.push_back({{0, 0, 1}, glm::normalize(Vec3{1, 0, -0.01})});
  cases.push_back({{0, 0, 1}, glm::normalize(Vec3{1, 0, 0.01})});
  const auto normals = directions(6, 200), feelers = directions(66, 200);
  for (size_t k = 0; k < normals.size(); ++k) cases.push_back({normals[k], feelers[k]});
  int inputs = 0;
  for (TransparencyModel model : {TransparencyModel::refraction, TransparencyModel::simple}) {
    for (const Surface& s : surfaces()) {
      for (const auto& [n, d] : cases) {
        ++inputs;
        const double mine = yours.surface_transmission(model, s.material, s.index, n, d);
        const double engine = surface_transmission(model, s.material, s.index, n, d);
        if (close(mine, engine)) continue;
        const std::string input = std::string(transparency_name(model)) + " model, " + s.name +
                                  ", face normal " + show(n) + ", feeler direction " + show(d) +
                                  " (direction . normal = " + show(glm::dot(d, n)) + ")";
        return failed(slot, input, show(mine), show(engine), difference(mine, engine),
                      transmission_hint(model, s, n, d, mine, engine));
      }
    }
  }
  return passed(slot, inputs);
}

// --- combine_crossings ------------------------------------------------------------------------

// One feeler as the engine hands it over: its crossings in order, and where its light is.
struct Feeler {
  std::vector<FeelerCrossing> crossings;
  double light_distance = 10.0;
};

std::string describe(const Feeler& f) {
  if (f.crossings.empty()) return "no crossing, light at " + show(f.light_distance);
  std::string s;
  for (const auto& c : f.crossings) {
    s += s.empty() ? "" : ", ";
    char b[200];
    std::snprintf(b, sizeof b, "{t %.17g, triangle %u, object %u, transmission %s", c.t, c.triangle,
                  c.object, show(c.transmission).c_str());
    s += b;
    if (c.attenuation > 0.0)
      s += std::string(c.entering ? ", entering" : ", leaving") + ", attenuation " +
           show(c.attenuation);
    s += "}";
  }
  return s + "; light at " + show(f.light_distance);
}

std::string describe(const FeelerResult& r) {
  std::string s = "transmittance " + show(r.transmittance) + ", blockers [";
  for (size_t i = 0; i < r.blockers.size(); ++i)
    s += (i ? ", " : "") + std::to_string(r.blockers[i]);
  s += "]";
  if (std::any_of(r.absorption.begin(), r.absorption.end(), [](double a) { return a != 1.0; }) ||
      r.absorption.size() != r.blockers.size()) {
    s += ", absorption [";
    for (size_t i = 0; i < r.absorption.size(); ++i) s += (i ? ", " : "") + show(r.absorption[i]);
    s += "]";
  }
  return s;
}

bool same(const FeelerResult& a, const FeelerResult& b) {
  if (!close(a.transmittance, b.transmittance) || a.blockers != b.blockers) return false;
  if (a.absorption.size() != b.absorption.size()) return false;
  for (size_t i = 0; i < a.absorption.size(); ++i)
    if (!close(a.absorption[i], b.absorption[i])) return false;
  return true;
}

// The ways of deciding that two neighbouring hits are one crossing: the engine's (same object,
// same distance to a relative 1e-9), and the classic wrong ones. These variants leave the
// absorption out (1 for every blocker): on a feeler through objects that absorb nothing they
// are what a student with that one mistake returns.
enum class Merge { engine, none, exact_distance, any_object, any_distance };

FeelerResult combine(const std::vector<FeelerCrossing>& cs, Merge merge, bool multiply = true) {
  FeelerResult r;
  r.transmittance = multiply ? 1.0 : 0.0;
  for (size_t i = 0; i < cs.size(); ++i) {
    bool one = false;
    if (i > 0) {
      const bool same_object = cs[i - 1].object == cs[i].object;
      const bool same_t = cs[i].t - cs[i - 1].t <= 1e-9 * (1.0 + cs[i].t);
      switch (merge) {
        case Merge::engine:
          one = same_object && same_t;
          break;
        case Merge::none:
          one = false;
          break;
        case Merge::exact_distance:
          one = same_object && cs[i].t == cs[i - 1].t;
          break;
        case Merge::any_object:
          one = same_t;
          break;
        case Merge::any_distance:
          one = same_object;
          break;
      }
    }
    if (one) continue;
    r.blockers.push_back(cs[i].triangle);
    r.absorption.push_back(1.0);
    if (multiply)
      r.transmittance *= cs[i].transmission;
    else
      r.transmittance += cs[i].transmission;
  }
  return r;
}

std::string combine_hint(const Feeler& f, const FeelerResult& mine, const FeelerResult& engine) {
  const std::vector<FeelerCrossing>& cs = f.crossings;
  const FeelerResult unabsorbed = combine(cs, Merge::engine);
  if (engine.blockers.size() > 1 && mine.blockers.size() <= 1 &&
      close(mine.transmittance, cs.front().transmission))
    return "the first blocker only: a feeler must see every surface up to the light, and multiply "
           "what each lets "
           "through (a glass ball is two surfaces; an opaque one anywhere makes it 0)";
  if (close(mine.transmittance, combine(cs, Merge::engine, false).transmittance) ||
      close(mine.transmittance, std::min(1.0, combine(cs, Merge::engine, false).transmittance)))
    return "transmissions added instead of multiplied: each surface lets through its share of what "
           "reached it, "
           "so the shares multiply";
  if (mine.blockers == engine.blockers && !close(engine.transmittance, unabsorbed.transmittance) &&
      close(mine.transmittance, unabsorbed.transmittance))
    return "the absorption left out: between entering an object of attenuation delta and leaving "
           "it, the light keeps exp(-delta d), d the distance between the two crossings";
  if (mine.blockers == engine.blockers && !close(mine.transmittance, engine.transmittance) &&
      std::any_of(cs.begin(), cs.end(), [](const FeelerCrossing& c) { return c.attenuation > 0; }))
    return "where a path inside begins and ends: from the crossing that enters the object to the "
           "one that leaves it; from the feeler's start (t = 0) when it leaves an object it never "
           "entered; up to light_distance when it enters one it never leaves";
  if (same(mine, combine(cs, Merge::none)))
    return "no merge of one surface's crossings at one distance: a feeler through an edge shared "
           "by two triangles "
           "of one object hits both (the tie rule, lesson 2), but crosses the surface once -- it "
           "was counted twice";
  if (same(mine, combine(cs, Merge::exact_distance)))
    return "the two hits of a shared edge come from two triangle tests and may differ in the last "
           "bits: one "
           "distance means equal to a relative 1e-9, t2 - t1 <= 1e-9 (1 + t2), not t1 == t2";
  if (same(mine, combine(cs, Merge::any_object)))
    return "the merge too wide: hits of different objects at one distance are two surfaces (two "
           "objects touching), "
           "each lets through its own share; merge only hits of the same object";
  if (same(mine, combine(cs, Merge::any_distance)))
    return "the merge too wide: one object crossed at two distances is two crossings (entering and "
           "leaving a ball); "
           "merge only hits of the same object at the same distance";
  if (close(mine.transmittance, engine.transmittance) && mine.blockers != engine.blockers) {
    std::vector<uint32_t> a = mine.blockers, b = engine.blockers;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a == b)
      return "the blockers nearest first, in the order the crossings come along the feeler";
    return "of the hits merged into one crossing, the blocker listed is the first of them (the "
           "lower triangle index)";
  }
  if (mine.blockers == engine.blockers && close(mine.transmittance, engine.transmittance))
    return "one absorption factor per blocker, exp(-delta d) at the blocker where a path inside "
           "ends, 1 at the others";
  return "";
}

// Feelers as a scene makes them: sorted by distance (ties by triangle index), with surfaces
// entered and left, opaque ones, shared edges (two hits of one object at one distance, equal or
// a few ulps apart), different objects touching at one distance, and objects that absorb:
// crossed through, a feeler that starts inside one, a light inside one, one inside another.
std::vector<Feeler> feelers() {
  std::vector<Feeler> out;
  auto add = [&](std::vector<FeelerCrossing> cs, double light = 10.0) {
    out.push_back({std::move(cs), light});
  };
  add({});
  add({{1.5, 7, 0, 0.86}});
  add({{1.5, 7, 0, 0.0}});
  add({{1.0, 3, 1, 0.86}, {2.0, 9, 1, 0.7}});                     // a ball: in, then out
  add({{1.0, 3, 1, 0.86}, {1.0, 4, 1, 0.86}, {2.0, 9, 1, 0.7}});  // in through an edge
  add({{1.0, 3, 1, 0.86}, {1.0, 4, 2, 0.5}, {2.0, 9, 1, 0.7}});   // two objects touching
  add({{1.0, 3, 1, 0.86}, {1.0 + 2e-16, 4, 1, 0.86}, {2.0, 9, 1, 0.7}, {2.0, 10, 1, 0.7}});
  add({{0.5, 12, 2, 0.9}, {0.5, 13, 2, 0.9}, {0.5, 14, 2, 0.9}, {3.0, 2, 0, 0.0}});  // a vertex
  // Absorbing glass (delta 0.3): a ball crossed through 1 unit of it; a feeler that starts
  // inside; a light inside; a bubble-free ball inside an absorbing block; an absorbing ball
  // entered through an edge.
  add({{1.0, 3, 1, 0.86, true, 0.3}, {2.0, 9, 1, 0.86, false, 0.3}});
  add({{0.75, 9, 1, 0.86, false, 0.3}});
  add({{1.0, 3, 1, 0.86, true, 0.3}}, 2.5);
  add({{1.0, 20, 4, 0.9, true, 0.1},
       {1.5, 3, 1, 0.86, true, 0.3},
       {2.5, 9, 1, 0.86, false, 0.3},
       {4.0, 21, 4, 0.9, false, 0.1}});
  add({{1.0, 3, 1, 0.86, true, 0.3}, {1.0, 4, 1, 0.86, true, 0.3}, {3.0, 9, 1, 0.86, false, 0.3}});
  std::mt19937 rng(606);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    std::vector<FeelerCrossing> cs;
    double t = 0.01 + u(rng);
    const int surfaces = 1 + static_cast<int>(u(rng) * 5);
    const double delta[3] = {0.0, u(rng) < 0.5 ? 0.0 : 0.5 * u(rng), 0.2};
    bool inside[3] = {false, u(rng) < 0.3, false};  // object 1 may hold the feeler's start
    for (int s = 0; s < surfaces; ++s) {
      const auto object = static_cast<uint32_t>(u(rng) * 3);
      const double share = u(rng) < 0.1 ? 0.0 : 0.3 + 0.7 * u(rng);
      auto triangle = static_cast<uint32_t>(u(rng) * 1000);
      const bool entering = !inside[object];
      inside[object] = entering;
      const double r = u(rng);
      const int hits = r < 0.6 ? 1 : r < 0.9 ? 2 : 3;  // 2 or 3: an edge or a vertex
      for (int h = 0; h < hits; ++h) {
        const double tie =
            h == 0 || u(rng) < 0.5 ? t : std::nextafter(std::nextafter(t, 10.0), 10.0);
        cs.push_back({tie, triangle, object, share, entering, delta[object]});
        triangle += 1 + static_cast<uint32_t>(u(rng) * 5);
      }
      if (u(rng) < 0.15) {  // another object touching this one at the same distance
        cs.push_back({t, triangle + 2000, object + 3, 0.3 + 0.7 * u(rng)});
      }
      t += 0.05 + u(rng);
    }
    add(cs, t + u(rng));
  }
  return out;
}

SlotVerdict check_combine_crossings(const PlugIns& yours) {
  const char* slot = "combine_crossings";
  if (!yours.combine_crossings) return not_written(slot);
  int inputs = 0;
  for (const Feeler& f : feelers()) {
    ++inputs;
    const FeelerResult mine = yours.combine_crossings(f.crossings, f.light_distance);
    const FeelerResult engine = combine_crossings(f.crossings, f.light_distance);
    if (same(mine, engine)) continue;
    return failed(slot, "crossings along the feeler " + describe(f), describe(mine),
                  describe(engine),
                  "transmittance " + difference(mine.transmittance, engine.transmittance),
                  combine_hint(f, mine, engine));
  }
  return passed(slot, inputs);
}

}  // namespace

std::vector<SlotVerdict> check_lesson_06(const PlugIns& yours) {
  return {check_surface_transmission(yours), check_combine_crossings(yours)};
}

}  // namespace raystep::student
