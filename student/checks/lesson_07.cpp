// Lesson 7's checks: the rules of the hierarchy of bounding spheres -- a triangle's sphere, a
// node's sphere, the octant, the big-triangle rule, the stop rule -- and the traversal's sphere
// test in the ray frame.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "geometry/sphere_frame.hpp"
#include "scene/scene.hpp"
#include "student/check.hpp"

namespace raystep::student {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool same_sphere(const BoundingSphere& a, const BoundingSphere& b) {
  return close(a.center, b.center) && close(a.radius, b.radius);
}

std::string describe(const Vec3& a, const Vec3& b, const Vec3& c) {
  return "triangle " + show(a) + " " + show(b) + " " + show(c);
}

std::string describe(const std::vector<BoundingSphere>& spheres) {
  std::string s = std::to_string(spheres.size()) + " triangle sphere(s):";
  for (const auto& t : spheres) s += " {" + show(t) + "}";
  return s;
}

// --- triangle_sphere --------------------------------------------------------------------------

std::vector<std::array<Vec3, 3>> triangles() {
  std::vector<std::array<Vec3, 3>> out;
  // An obtuse triangle (where the box centre, the centroid and the circumcentre all differ), a
  // right angle, one flat in a coordinate plane, a sliver, and a triangle of lesson 7's scene.
  out.push_back({Vec3{0, 0, 0}, Vec3{10, 0, 0}, Vec3{1, 1, 0}});
  out.push_back({Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{0, 2, 0}});
  out.push_back({Vec3{1, 2, 3}, Vec3{1, 5, 3}, Vec3{1, 2, 7}});
  out.push_back({Vec3{0, 0, 0}, Vec3{100, 0.001, 0}, Vec3{50, 0.002, 0.001}});
  const Scene& scene = lesson_scene(7);
  for (uint32_t t = 0; t < scene.triangles.size(); t += 97)
    out.push_back({scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2)});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int k = 0; k < 2000; ++k)
    out.push_back(
        {Vec3{u(rng), u(rng), u(rng)}, Vec3{u(rng), u(rng), u(rng)}, Vec3{u(rng), u(rng), u(rng)}});
  return out;
}

Vec3 box_centre(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (glm::min(a, glm::min(b, c)) + glm::max(a, glm::max(b, c))) * 0.5;
}

double farthest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return std::max({glm::length(a - p), glm::length(b - p), glm::length(c - p)});
}

std::string triangle_sphere_hint(const Vec3& a, const Vec3& b, const Vec3& c,
                                 const BoundingSphere& mine, const BoundingSphere& engine) {
  const Vec3 centroid = (a + b + c) / 3.0;
  const Vec3 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
  if (close(mine.center, centroid) && !close(centroid, engine.center))
    return "the centroid instead of the box centre: the mean of the corners is another point; the "
           "sphere is "
           "centred on the centre of the triangle's bounding box, (min + max) / 2 per axis";
  if (close(mine.center, engine.center)) {
    if (close(mine.radius, glm::length(hi - lo) / 2))
      return "the half diagonal as radius: that sphere holds the whole box, bigger than needed; "
             "the radius is the "
             "distance from the centre to the farthest of the three corners";
    if (close(mine.radius, std::min({glm::length(a - engine.center), glm::length(b - engine.center),
                                     glm::length(c - engine.center)})))
      return "the distance to the nearest corner: the sphere must hold all three, take the "
             "farthest";
    if (close(mine.radius, engine.radius * engine.radius))
      return "the squared distance: take its square root";
    return "the right centre, a wrong radius: the distance from the centre to the farthest corner";
  }
  if (close(mine.radius, farthest(mine.center, a, b, c)))
    return "a sphere through the farthest corner, but about another centre: the centre of the "
           "bounding box";
  return "";
}

SlotVerdict check_triangle_sphere(const PlugIns& yours) {
  const char* slot = "triangle_sphere";
  if (!yours.triangle_sphere) return not_written(slot);
  int inputs = 0;
  for (const auto& [a, b, c] : triangles()) {
    ++inputs;
    const BoundingSphere mine = yours.triangle_sphere(a, b, c);
    const BoundingSphere engine = triangle_bounding_sphere(a, b, c);
    if (same_sphere(mine, engine)) continue;
    return failed(slot, describe(a, b, c), show(mine), show(engine),
                  "centre " + show(mine.center - engine.center) + ", radius " +
                      difference(mine.radius, engine.radius),
                  triangle_sphere_hint(a, b, c, mine, engine));
  }
  return passed(slot, inputs);
}

// --- node_sphere ------------------------------------------------------------------------------

// The node sphere built from the spheres' centres alone, or with the radii: the variants a
// hint recognises.
BoundingSphere box_sphere(const std::vector<BoundingSphere>& spheres, bool radii_in_box,
                          bool radii_in_radius, bool half_diagonal = false) {
  Vec3 lo(kInfinity), hi(-kInfinity);
  for (const auto& s : spheres) {
    const double r = radii_in_box ? s.radius : 0.0;
    lo = glm::min(lo, s.center - r);
    hi = glm::max(hi, s.center + r);
  }
  const Vec3 c = (lo + hi) * 0.5;
  double radius = 0.0;
  for (const auto& s : spheres)
    radius = std::max(radius, glm::length(s.center - c) + (radii_in_radius ? s.radius : 0.0));
  if (half_diagonal) radius = glm::length(hi - lo) / 2;
  return {c, radius};
}

std::string node_sphere_hint(const std::vector<BoundingSphere>& spheres, const BoundingSphere& mine,
                             const BoundingSphere& engine) {
  Vec3 mean(0.0);
  for (const auto& s : spheres) mean += s.center / static_cast<double>(spheres.size());
  if (close(mine.center, mean) && !close(mean, engine.center))
    return "the centroid instead of the box centre: the node's centre is the centre of the "
           "bounding box of its "
           "triangles' spheres, not the mean of their centres";
  if (same_sphere(mine, box_sphere(spheres, false, true)) ||
      same_sphere(mine, box_sphere(spheres, false, false)) ||
      same_sphere(mine, box_sphere(spheres, true, false)))
    return "the node sphere from the triangles' centres only, not their radii: it must hold each "
           "triangle's whole "
           "sphere -- the box of the spheres (centre -+ radius) and R = max(|c_i - c| + r_i)";
  if (same_sphere(mine, box_sphere(spheres, true, true, true)))
    return "the half diagonal as radius: the sphere around the whole box is bigger than needed; "
           "R = max(|c_i - c| + r_i) just holds every triangle's sphere";
  if (close(mine.center, engine.center) && mine.radius > engine.radius)
    return "the right centre, a radius bigger than needed: R = max(|c_i - c| + r_i), the farthest "
           "sphere's far side";
  return "";
}

std::vector<std::vector<BoundingSphere>> sphere_lists() {
  std::vector<std::vector<BoundingSphere>> out;
  out.push_back({{Vec3{1, 2, 3}, 0.5}});
  out.push_back({{Vec3{0, 0, 0}, 1.0}, {Vec3{4, 0, 0}, 0.1}});  // one big, one small
  out.push_back({{Vec3{0, 0, 0}, 3.0}, {Vec3{1, 0, 0}, 0.5}});  // one inside the other
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-5.0, 5.0), r(0.01, 2.0);
  for (int k = 0; k < 500; ++k) {
    std::vector<BoundingSphere> list(1 + k % 9);
    for (auto& s : list) s = {Vec3{u(rng), u(rng), u(rng)}, r(rng)};
    out.push_back(list);
  }
  return out;
}

SlotVerdict check_node_sphere(const PlugIns& yours) {
  const char* slot = "node_sphere";
  if (!yours.node_sphere) return not_written(slot);
  int inputs = 0;
  for (const auto& spheres : sphere_lists()) {
    ++inputs;
    const BoundingSphere mine = yours.node_sphere(spheres);
    const BoundingSphere engine = enclosing_sphere(spheres);
    if (same_sphere(mine, engine)) continue;
    return failed(slot, describe(spheres), show(mine), show(engine),
                  "centre " + show(mine.center - engine.center) + ", radius " +
                      difference(mine.radius, engine.radius),
                  node_sphere_hint(spheres, mine, engine));
  }
  return passed(slot, inputs);
}

// --- octant -----------------------------------------------------------------------------------

int octant_with(const Vec3& p, const Vec3& c, bool or_equal, bool z_first) {
  const auto above = [&](double a, double b) { return or_equal ? a >= b : a > b; };
  const int x = above(p.x, c.x), y = above(p.y, c.y), z = above(p.z, c.z);
  return z_first ? (z | y << 1 | x << 2) : (x | y << 1 | z << 2);
}

SlotVerdict check_octant(const PlugIns& yours) {
  const char* slot = "octant";
  if (!yours.octant) return not_written(slot);
  std::vector<std::pair<Vec3, Vec3>> cases;  // (triangle centre, node centre)
  const Vec3 node{0.5, -1.0, 2.0};
  // Every octant, then centres on the node's planes (equal counts as below).
  for (int k = 0; k < 8; ++k)
    cases.push_back(
        {node + Vec3{k & 1 ? 0.3 : -0.3, k & 2 ? 0.2 : -0.2, k & 4 ? 0.1 : -0.1}, node});
  for (int k = 0; k < 8; ++k)
    cases.push_back({node + Vec3{k & 1 ? 0.0 : -0.3, k & 2 ? 0.0 : 0.2, k & 4 ? 0.0 : 0.1}, node});
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 300; ++k)
    cases.push_back({Vec3{u(rng), u(rng), u(rng)}, Vec3{u(rng), u(rng), u(rng)}});
  int inputs = 0;
  for (const auto& [p, c] : cases) {
    ++inputs;
    const int mine = yours.octant(p, c);
    const int engine = octant_of(p, c);
    if (mine == engine) continue;
    std::string hint;
    if (mine == octant_with(p, c, false, true))
      hint =
          "octant bits in the wrong order: bit 0 (value 1) is x above the node's centre, bit 1 (2) "
          "is y, "
          "bit 2 (4) is z";
    else if (mine == octant_with(p, c, true, false))
      hint =
          ">= instead of >: a centre on the node's plane (equal coordinate) counts as below, "
          "strictly above "
          "sets the bit";
    else if (mine == (7 - engine))
      hint =
          "every bit inverted: a bit is set when the triangle's centre is above the node's, not "
          "below";
    else if (mine < 0 || mine > 7)
      hint = "an octant is a number from 0 to 7, three bits: one per axis";
    return failed(slot, "triangle centre " + show(p) + ", node centre " + show(c),
                  std::to_string(mine), std::to_string(engine), "", hint);
  }
  return passed(slot, inputs);
}

// --- is_big -----------------------------------------------------------------------------------

SlotVerdict check_is_big(const PlugIns& yours) {
  const char* slot = "is_big";
  if (!yours.is_big) return not_written(slot);
  std::vector<std::pair<double, double>> cases;  // (triangle radius, node radius)
  for (double node : {5.66, 1.0, 0.37}) {
    for (double share : {0.0, 0.1, 0.2, 0.24, 0.25, 0.26, 0.4, 0.5, 0.51, 0.75, 1.0})
      cases.push_back({node * share, node});
    cases.push_back({node / 4, node});  // exactly a quarter: not big
    cases.push_back({node / 2, node});
    cases.push_back({std::nextafter(node / 4, 10.0 * node), node});
  }
  int inputs = 0;
  for (const auto& [r, big_r] : cases) {
    ++inputs;
    const bool mine = yours.is_big(r, big_r);
    const bool engine = is_big_for_node(r, big_r);
    if (mine == engine) continue;
    std::string hint;
    if (r == big_r / 4 && mine)
      hint =
          "big rule with >= instead of >: a triangle whose radius is exactly R / 4 is not big (r > "
          "R / 4)";
    else if (!mine && r > big_r / 4 && r <= big_r / 2)
      hint = "big rule with R/2: big begins at a quarter of the node's radius, r > R / 4";
    else if (mine && r < big_r / 4)
      hint = "the comparison reversed: a triangle is big when its radius exceeds R / 4";
    return failed(slot,
                  "triangle radius " + show(r) + ", node radius " + show(big_r) +
                      " (R / 4 = " + show(big_r / 4) + ")",
                  show(mine), show(engine), "", hint);
  }
  return passed(slot, inputs);
}

// --- stays_leaf -------------------------------------------------------------------------------

SlotVerdict check_stays_leaf(const PlugIns& yours) {
  const char* slot = "stays_leaf";
  if (!yours.stays_leaf) return not_written(slot);
  int inputs = 0;
  for (size_t n = 0; n <= 9; ++n) {
    for (size_t to_split = 0; to_split <= n; ++to_split) {
      for (size_t fullest = 0; fullest <= to_split; ++fullest) {
        if (to_split > 0 && fullest == 0) continue;  // the triangles sent down go somewhere
        ++inputs;
        const bool mine = yours.stays_leaf(n, to_split, fullest);
        const bool engine = stays_leaf(n, to_split, fullest);
        if (mine == engine) continue;
        std::string hint;
        if (!mine && n <= 1)
          hint = "a node of one triangle (or none) is a leaf: there is nothing to split";
        else if (!mine && fullest == to_split)
          hint =
              "stop rule without the no-progress test: when one octant receives every triangle the "
              "node tried to "
              "send down, the child would be the node again, and the split would go on for ever";
        else if (mine && to_split == 0)
          hint =
              "when every triangle is big nothing is sent down: that is not \"no progress\" "
              "(to_split = 0); the "
              "node keeps its big triangles and has no children";
        else if (mine && fullest < to_split)
          hint = "the split makes progress when the triangles sent down go to more than one octant";
        return failed(slot,
                      std::to_string(n) + " triangles, " + std::to_string(to_split) +
                          " to split, fullest octant " + std::to_string(fullest),
                      show(mine), show(engine), "", hint);
      }
    }
  }
  return passed(slot, inputs);
}

// --- sphere_hit -------------------------------------------------------------------------------

SlotVerdict check_sphere_hit(const PlugIns& yours) {
  const char* slot = "sphere_hit";
  if (!yours.sphere_hit) return not_written(slot);
  struct Case {
    Vec3 c;
    double r, t_max;
  };
  std::vector<Case> cases = {
      {{0, 0, 5}, 1, kInfinity},  {{0.5, 0.5, 5}, 1, kInfinity},
      {{2, 0, 5}, 1, kInfinity},  {{0, 1, 5}, 1, kInfinity},
      {{-1, 0, 5}, 1, kInfinity},  // tangent: cx^2 + cy^2 = R^2 exactly
      {{0, 0, -5}, 1, kInfinity}, {{0, 0, -0.5}, 1, kInfinity},  // behind; around the origin
      {{0, 0, -1}, 1, kInfinity},                                // ends exactly at the origin
      {{0, 0, 5}, 1, 3},          {{0, 0, 5}, 1, 4},
      {{0, 0, 5}, 1, 4.5},  // beyond, at, across t_max
      {{0, 0, 5}, 1, 10},         {{0.5, 0, -5}, 1, 3},
  };
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-4.0, 4.0), r(0.1, 3.0), t(0.0, 6.0);
  for (int k = 0; k < 1000; ++k)
    cases.push_back({{u(rng), u(rng), u(rng)}, r(rng), k % 2 ? kInfinity : t(rng)});
  int inputs = 0;
  for (const Case& k : cases) {
    ++inputs;
    const bool mine = yours.sphere_hit(k.c, k.r, k.t_max);
    const bool engine = sphere_hit_in_frame(k.c, k.r, k.t_max);
    if (mine == engine) continue;
    const bool axis = k.c.x * k.c.x + k.c.y * k.c.y <= k.r * k.r;
    std::string hint;
    if (mine && axis && k.c.z + k.r <= 0.0)
      hint =
          "the sphere behind the origin: the ray starts at the origin and runs along +Z, so a "
          "sphere with "
          "cz + R <= 0 lies wholly behind it";
    else if (mine && axis && k.c.z - k.r >= k.t_max)
      hint =
          "the sphere test ignoring t_max: a sphere that begins beyond t_max (cz - R >= t_max) "
          "holds nothing "
          "a feeler could meet before its light";
    else if (!mine && axis && k.c.x * k.c.x + k.c.y * k.c.y == k.r * k.r)
      hint =
          "< instead of <=: a ray exactly tangent to a sphere may still touch a triangle on it (a "
          "shared edge)";
    else if (!mine && axis && k.c.z < 0.0 && k.c.z + k.r > 0.0)
      hint =
          "a sphere around the origin is hit: the ray starts inside it (cz + R > 0 is enough, cz "
          "need not be > 0)";
    else if (!mine && axis && k.c.z > k.t_max && k.c.z - k.r < k.t_max)
      hint =
          "a sphere whose centre is beyond t_max but which begins before it may hold a blocker: cz "
          "- R < t_max";
    else if (mine != axis && (k.c.x * k.c.x + k.c.y * k.c.y <= k.r) == mine)
      hint = "compare cx^2 + cy^2 with R^2, not with R";
    return failed(slot,
                  "sphere centre in the ray frame " + show(k.c) + ", radius " + show(k.r) +
                      ", t_max " + show(k.t_max),
                  show(mine), show(engine), "", hint);
  }
  return passed(slot, inputs);
}

}  // namespace

std::vector<SlotVerdict> check_lesson_07(const PlugIns& yours) {
  return {check_triangle_sphere(yours), check_node_sphere(yours), check_octant(yours),
          check_is_big(yours),          check_stays_leaf(yours),  check_sphere_hit(yours)};
}

}  // namespace raystep::student
