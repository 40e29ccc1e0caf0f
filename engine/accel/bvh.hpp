#pragma once
// A bounding volume hierarchy of axis-aligned boxes, built with the surface area heuristic
// (SAH) over binned centroids: the engine's default for final renders (lesson 7, "what a SAH
// BVH does differently"). Where the sphere tree cuts space into fixed octants, the BVH cuts
// the triangle list where the expected cost of a ray is least:
//     cost(split) = C_node + (A_left / A) N_left C_tri + (A_right / A) N_right C_tri,
// A the surface areas of the boxes (the chance that a ray through the parent hits a child).
//
// Memory is laid out for speed: 32-byte nodes (two per cache line), children side by side,
// triangles copied in leaf order as (v0, e1, e2) in float so a leaf's triangles are
// contiguous. Traversal is scalar, single ray, nearest child first, with a small stack.
#include <glm/vec3.hpp>
#include <vector>

#include "accel/accelerator.hpp"

namespace raystep {

struct BvhStats {
  size_t nodes = 0, leaves = 0;
  int depth = 0;
  double build_seconds = 0.0;
  size_t bytes = 0;  // nodes + triangle copies + index
};

class Bvh final : public Accelerator {
 public:
  struct alignas(32) Node {
    float lo[3];
    uint32_t first;  // interior: index of the left child (the right is first + 1); leaf: first triangle
    float hi[3];
    uint32_t count;  // 0 for an interior node; else the number of triangles in the leaf
  };
  struct Tri {
    glm::vec3 v0, e1, e2;  // A, B - A, C - A
  };

  explicit Bvh(const Scene& scene);

  std::string name() const override { return "bvh"; }
  std::optional<Hit> nearest(const RayQuery& query, TraversalCounts& counts,
                             TraversalObserver* observer) const override;
  void all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                TraversalCounts& counts, TraversalObserver* observer) const override;

  const BvhStats& stats() const { return stats_; }
  const std::vector<Node>& nodes() const { return nodes_; }

 private:
  void build(const Scene& scene);
  template <bool kAnyOrder, class OnHit>
  void traverse(const RayQuery& query, float t_max, TraversalCounts& counts, OnHit&& on_hit) const;

  std::vector<Node> nodes_;
  std::vector<Tri> tris_;
  std::vector<uint32_t> index_;  // leaf order -> scene triangle
  BvhStats stats_;
};

}  // namespace raystep
