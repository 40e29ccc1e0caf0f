#pragma once
// Embree 3 as an accelerator: the professional reference the BVH is measured against
// (bench/), and an option for final renders (--accel embree). Built only when Embree is found,
// into the module libraystep_embree.so that the engine loads when a run asks for it
// (accel/embree_module.hpp).
#include <memory>

#include "accel/accelerator.hpp"

namespace raystep {

class EmbreeAccelerator final : public Accelerator {
 public:
  explicit EmbreeAccelerator(const Scene& scene);
  ~EmbreeAccelerator() override;

  std::string name() const override { return accel_name(AccelKind::embree); }
  std::optional<Hit> nearest(const RayQuery& query, TraversalCounts& counts,
                             TraversalObserver* observer) const override;
  void all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                TraversalCounts& counts, TraversalObserver* observer) const override;

  double build_seconds() const { return build_seconds_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  double build_seconds_ = 0.0;
};

}  // namespace raystep
