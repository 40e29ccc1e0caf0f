#pragma once
// Lesson 7: the original's hierarchy of bounding spheres (SPEC 7), built as written.
//
//  1. Each triangle gets a sphere: its centre is the centre of the triangle's axis-aligned
//     bounding box, its radius the largest distance from that centre to a vertex.
//  2. step(node): the node's sphere encloses the spheres of all its triangles. Space is cut
//     into the 8 octants around that sphere's centre, and each triangle goes to the octant
//     holding its sphere's centre -- except "big" triangles, whose sphere's radius exceeds a
//     quarter of the node's: they stay in the node's own list, since they would spread their
//     child's sphere over most of the parent's. Empty octants are dropped. The split stops
//     when a node holds one triangle, or when it makes no progress (one child would receive
//     every triangle the node tried to split).
//  3. Traversal: a ray that misses a node's sphere skips the whole node; otherwise the node's
//     own (big) triangles are tested, then its children (or, in a leaf, its triangles).
//
// Each rule is one function of accel/sphere_tree_rules.hpp, called through the plug-in points
// (plugins/plug_ins.hpp) so that a student's rules build the tree in raystep-student.
// The sphere test runs in the ray's frame (geometry/sphere_frame.hpp). Children are visited in
// the order they were stored (the original), or nearest first, skipping any child whose sphere
// begins beyond the nearest hit found so far (a documented improvement: --sphere-order).
#include <vector>

#include "accel/accelerator.hpp"
#include "accel/sphere_tree_rules.hpp"

namespace raystep {

struct SphereTreeStats {
  size_t nodes = 0, leaves = 0;
  int depth = 0;                      // levels below the root
  std::vector<size_t> big_per_level;  // big triangles kept in the nodes of each level
  std::vector<size_t> nodes_per_level;
  size_t largest_leaf = 0;  // triangles in the fullest leaf
};

class SphereTree final : public Accelerator {
 public:
  struct Node {
    Vec3 center{0.0};
    double radius = 0.0;
    uint32_t first_child = 0, child_count = 0;  // children are contiguous in nodes()
    uint32_t first = 0, count = 0;              // this node's own triangles in triangle_order()
    int level = 0;
  };

  SphereTree(const Scene& scene, TriangleTest test, bool nearest_first);

  std::string name() const override { return accel_name(AccelKind::spheres); }
  std::optional<TriangleTest> triangle_test() const override { return test_; }
  std::optional<Hit> nearest(const RayQuery& query, TraversalCounts& counts,
                             TraversalObserver* observer) const override;
  void all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                TraversalCounts& counts, TraversalObserver* observer) const override;

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& triangle_order() const { return order_; }
  const SphereTreeStats& stats() const { return stats_; }

 private:
  void build();
  template <class OnTriangle>
  void traverse(const RayQuery& query, TraversalCounts& counts, TraversalObserver* observer,
                const double* best_t, OnTriangle&& on_triangle) const;
  template <class SphereTest, class OnTriangle>
  void walk(const RayQuery& query, TraversalCounts& counts, TraversalObserver* observer,
            const double* best_t, const SphereTest& sphere_hit, OnTriangle& on_triangle) const;

  const Scene& scene_;
  TriangleTest test_;
  bool nearest_first_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;
  SphereTreeStats stats_;
};

}  // namespace raystep
