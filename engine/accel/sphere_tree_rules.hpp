#pragma once
// Lesson 7: the rules that build and walk the original's hierarchy of bounding spheres (SPEC 7),
// one function each, so that accel/sphere_tree.cpp reads as the algorithm and a student can
// write each rule (lessons/07-hierarchies).
#include <cstddef>
#include <vector>

#include "core/vec.hpp"
#include "geometry/sphere_frame.hpp"

namespace raystep {

struct BoundingSphere {
  Vec3 center{0.0};
  double radius = 0.0;
};

// Step 1, a triangle's sphere: centred on the centre of its axis-aligned bounding box, with the
// largest distance from that centre to a corner as its radius.
BoundingSphere triangle_bounding_sphere(const Vec3& a, const Vec3& b, const Vec3& c);

// Step 2, a node's sphere: centred on the centre of the bounding box of its triangles' spheres,
// with the smallest radius that holds every one of them (the farthest centre plus its radius).
BoundingSphere enclosing_sphere(const std::vector<BoundingSphere>& triangle_spheres);

// Which of the 8 octants about the node's centre a triangle goes to, by its sphere's centre:
// bit 0 for x above the node centre's, bit 1 for y, bit 2 for z (strictly above; equal is below).
int octant_of(const Vec3& triangle_center, const Vec3& node_center);

// A triangle is "big" for a node when its sphere's radius exceeds a quarter of the node's: it
// stays in the node's own list instead of going down to an octant.
inline bool is_big_for_node(double triangle_radius, double node_radius) {
  return triangle_radius > node_radius / 4;
}

// The stop rule: a node stays a leaf when it holds one triangle or none, or when splitting makes
// no progress: one octant would receive every triangle the node tried to send down (to_split,
// the triangles that are not big; fullest_octant, how many the fullest octant received).
inline bool stays_leaf(size_t triangles, size_t to_split, size_t fullest_octant) {
  return triangles <= 1 || (to_split > 0 && fullest_octant == to_split);
}

// Step 3, the sphere test of the traversal, in the ray's frame (geometry/sphere_frame.hpp): the
// +Z axis passes within the radius of the centre, and the sphere begins before t_max.
inline bool sphere_hit_in_frame(const Vec3& c, double radius, double t_max) {
  return ray_frame_hits_sphere(c, radius) && c.z - radius < t_max;
}

}  // namespace raystep
