#pragma once
// Lesson 1: test every triangle and keep the nearest. O(n) per ray: the reference the other
// accelerators are checked against, and the baseline the hierarchy of lesson 7 must beat.
#include "accel/accelerator.hpp"

namespace raystep {

class BruteForce final : public Accelerator {
 public:
  BruteForce(const Scene& scene, TriangleTest test) : scene_(scene), test_(test) {}
  std::string name() const override { return accel_name(AccelKind::brute); }
  std::optional<TriangleTest> triangle_test() const override { return test_; }
  std::optional<Hit> nearest(const RayQuery& query, TraversalCounts& counts,
                             TraversalObserver* observer) const override;
  void all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                TraversalCounts& counts, TraversalObserver* observer) const override;

 private:
  const Scene& scene_;
  TriangleTest test_;
};

}  // namespace raystep
