// Lesson 7's classic mistakes. Most keep every sphere bounding -- too big, or the tree shaped
// otherwise -- and so cannot change the picture, only the spheres a ray tests (shows_in=tree in
// mistakes.tsv); a node sphere that does not hold its triangles' spheres loses triangles, and
// that shows in the picture.
#include <algorithm>
#include <limits>

#include "geometry/sphere_frame.hpp"
#include "mistakes.hpp"

namespace {

using namespace raystep;

// The centroid instead of the box centre (still a bounding sphere: the farthest corner is on it).
BoundingSphere centroid_sphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 m = (a + b + c) / 3.0;
  return {m, std::max({glm::length(a - m), glm::length(b - m), glm::length(c - m)})};
}

// The half diagonal of the box as radius (bounding, but bigger than needed).
BoundingSphere box_sphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
  return {(lo + hi) * 0.5, glm::length(hi - lo) / 2};
}

// The node sphere from the triangles' centres only: their radii forgotten, it no longer holds
// them, and rays miss triangles that stick out of it.
BoundingSphere centres_only(const std::vector<BoundingSphere>& spheres) {
  Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& s : spheres) {
    lo = glm::min(lo, s.center);
    hi = glm::max(hi, s.center);
  }
  const Vec3 center = (lo + hi) * 0.5;
  double r = 0.0;
  for (const auto& s : spheres) r = std::max(r, glm::length(s.center - center));
  return {center, r};
}

// Octant bits in the wrong order: z in bit 0, x in bit 2.
int z_first(const Vec3& p, const Vec3& c) {
  return (p.z > c.z ? 1 : 0) | (p.y > c.y ? 2 : 0) | (p.x > c.x ? 4 : 0);
}

// Big from half the node's radius.
bool big_at_half(double r, double node_radius) { return r > node_radius / 2; }

// The stop rule without the no-progress test: only a node of one triangle stops. (Not in
// mistakes.tsv: lesson 7's scene never sends every triangle of a node to one octant, so its
// tree, and every ray tree, stay the same; the check still recognises it.)
bool one_triangle_only(size_t triangles, size_t, size_t) { return triangles <= 1; }

// The sphere test ignoring the sphere behind the ray's origin.
bool behind_too(const Vec3& c, double radius, double t_max) {
  return c.x * c.x + c.y * c.y <= radius * radius && c.z - radius < t_max;
}

}  // namespace

RAYSTEP_MISTAKE(centroid_not_box_centre) { p.triangle_sphere = centroid_sphere; }
RAYSTEP_MISTAKE(half_diagonal_radius) { p.triangle_sphere = box_sphere; }
RAYSTEP_MISTAKE(node_sphere_centres_only) { p.node_sphere = centres_only; }
RAYSTEP_MISTAKE(octant_bits_reversed) { p.octant = z_first; }
RAYSTEP_MISTAKE(big_at_half_radius) { p.is_big = big_at_half; }
RAYSTEP_MISTAKE(no_progress_test) { p.stays_leaf = one_triangle_only; }
RAYSTEP_MISTAKE(sphere_behind_origin) { p.sphere_hit = behind_too; }
