// Lesson 2's classic mistakes.
#include "mistakes.hpp"

namespace {

using namespace raystep;

// The three edge functions of the origin against the triangle's edges (README, step 3).
struct EdgeFunctions {
  double ab, bc, ca;
};
EdgeFunctions edge_functions(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {a.x * b.y - a.y * b.x, b.x * c.y - b.y * c.x, c.x * a.y - c.y * a.x};
}

// Steps 3 to 5 once step 3 has said "inside" (steps 1-2 only save time, so they are left out).
std::optional<TriangleHit> hit_when_inside(const Vec3& a, const Vec3& b, const Vec3& c,
                                           const EdgeFunctions& e) {
  const double nz = e.ab + e.bc + e.ca;
  if (nz == 0.0) return std::nullopt;
  const Vec3 n = glm::cross(b - a, c - a);
  const double z = glm::dot(n, a) / n.z;
  if (!(z > 0.0)) return std::nullopt;
  return TriangleHit{z, e.ca / nz, e.ab / nz};
}

// The tie rule written with strict inequalities: a ray exactly through an edge misses both
// triangles that share it.
std::optional<TriangleHit> strict_ties(const Vec3& a, const Vec3& b, const Vec3& c) {
  const EdgeFunctions e = edge_functions(a, b, c);
  const bool inside = (e.ab > 0 && e.bc > 0 && e.ca > 0) || (e.ab < 0 && e.bc < 0 && e.ca < 0);
  if (!inside) return std::nullopt;
  return hit_when_inside(a, b, c, e);
}

// Only counter-clockwise triangles accepted: every triangle that faces the ray is lost.
std::optional<TriangleHit> counter_clockwise_only(const Vec3& a, const Vec3& b, const Vec3& c) {
  const EdgeFunctions e = edge_functions(a, b, c);
  if (!(e.ab >= 0 && e.bc >= 0 && e.ca >= 0)) return std::nullopt;
  return hit_when_inside(a, b, c, e);
}

// The rotation about OZ turned the wrong way (sin alpha's sign): the frame's +Z is the direction
// mirrored in the plane x = 0, which is exactly what the engine builds for (-dx, dy, dz).
Frame alpha_turned_the_wrong_way(const Vec3& d) { return Frame::from_direction({-d.x, d.y, d.z}); }

}  // namespace

RAYSTEP_MISTAKE(strict_tie_rule) { p.triangle_in_frame = strict_ties; }
RAYSTEP_MISTAKE(one_orientation_only) { p.triangle_in_frame = counter_clockwise_only; }
RAYSTEP_MISTAKE(alpha_sign) { p.from_direction = alpha_turned_the_wrong_way; }
