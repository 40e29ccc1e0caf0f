// Lesson 7: your hierarchy of bounding spheres. Write the six functions below, then run, from
// the repository's root,
//
//     ./scripts/lesson.sh 07
//
// which builds this file, checks each function against the engine, renders the lesson's scene
// with your code (out/lesson-07-yours.png) and, where your picture or your ray tree differs
// from the engine's, shows the first ray where the two trees part. Until a function is written,
// raystep-student uses the engine's own and says so.
//
// The engine's sphere tree (engine/accel/sphere_tree.cpp) calls these rules while it builds the
// tree (the first five) and while a ray walks it (the last). The lesson's README, section 2,
// derives each rule. A sphere that is too big still bounds: the picture stays right and only
// the count of sphere and triangle tests in the ray tree shows it.
#include "student/lesson_api.hpp"

namespace raystep::student {

// Step 1: the bounding sphere of the triangle with corners a, b, c (world coordinates).
BoundingSphere triangle_sphere(const Vec3& a, const Vec3& b, const Vec3& c) {
  (void)a;
  (void)b;
  (void)c;
  not_written_yet();  // replace this line with your code
}

// Step 2: the sphere of a node, from the spheres of the triangles it holds (at least one).
BoundingSphere node_sphere(const std::vector<BoundingSphere>& triangle_spheres) {
  (void)triangle_spheres;
  not_written_yet();  // replace this line with your code
}

// Step 2: which of the node's eight octants (0 to 7) a triangle goes down to, from the centre
// of the triangle's sphere and the centre of the node's sphere. The numbering is the
// coursework's (README section 2); the tree's shape, and so the ray tree, depend on it.
int octant(const Vec3& triangle_center, const Vec3& node_center) {
  (void)triangle_center;
  (void)node_center;
  not_written_yet();  // replace this line with your code
}

// Step 2: is a triangle of sphere radius triangle_radius "big" for a node of sphere radius
// node_radius (it then stays in the node's own list instead of going down to an octant)?
bool is_big(double triangle_radius, double node_radius) {
  (void)triangle_radius;
  (void)node_radius;
  not_written_yet();  // replace this line with your code
}

// The stop rule: does a node stay a leaf (keeping all its triangles)?
//   triangles:      how many triangles the node holds;
//   to_split:       how many of them are not big (those the node tried to send down);
//   fullest_octant: how many triangles the fullest of the eight octants received.
bool stays_leaf(size_t triangles, size_t to_split, size_t fullest_octant) {
  (void)triangles;
  (void)to_split;
  (void)fullest_octant;
  not_written_yet();  // replace this line with your code
}

// Step 3: does the ray meet a node's sphere before t_max? The sphere is given in the ray's own
// frame (lesson 2: the ray starts at the origin and runs along +Z); radius is unchanged by the
// frame; t_max: how far the ray may go (the light's distance for a feeler, infinity otherwise).
bool sphere_hit(const Vec3& center_in_frame, double radius, double t_max) {
  (void)center_in_frame;
  (void)radius;
  (void)t_max;
  not_written_yet();  // replace this line with your code
}

}  // namespace raystep::student

RAYSTEP_PLUG_IN(p) {
  p.triangle_sphere = raystep::student::triangle_sphere;
  p.node_sphere = raystep::student::node_sphere;
  p.octant = raystep::student::octant;
  p.is_big = raystep::student::is_big;
  p.stays_leaf = raystep::student::stays_leaf;
  p.sphere_hit = raystep::student::sphere_hit;
}
