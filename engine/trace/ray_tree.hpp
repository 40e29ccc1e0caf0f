#pragma once
// The ray-tree recorder: it watches the tracer follow one pixel (RayObserver) and keeps every
// ray it cast -- primary, reflected, refracted, shadow -- with its frame, hit, coefficients,
// light terms and the bounding spheres it tested. Written out by ray_tree_json.hpp; drawn by
// the inspector. Plain data: no JSON here.
#include <optional>
#include <vector>

#include "render/ray_observer.hpp"

namespace raystep {

struct RayNode {
  int id = 0;
  RayStart start;
  std::optional<SurfaceRecord> surface;
  std::optional<SecondaryRecord> secondary;
  std::vector<LightRecord> lights;
  std::vector<std::pair<uint32_t, bool>> spheres_tested;  // (sphere-tree node, hit?)
  uint64_t triangles_tested = 0;
  RayResult result;
  std::vector<int> children;  // ids of the rays this one spawned, in the order they were cast
};

// One primary ray's whole recursion.
struct RayTree {
  Vec2 point{0.0};            // the image point the primary ray went through
  std::vector<RayNode> rays;  // rays[0] is the primary ray; ids are indices
  const RayNode& root() const { return rays.front(); }
};

class RayTreeRecorder final : public RayObserver {
 public:
  // Starts a new tree; the previous one is returned by take().
  RayTree take();

  int begin_ray(const RayStart& start) override;
  void surface(int ray, const SurfaceRecord& s) override;
  void secondary(int ray, const SecondaryRecord& s) override;
  void light(int ray, const LightRecord& l) override;
  void end_ray(int ray, const RayResult& r) override;
  void sphere_tested(uint32_t node, bool hit) override;
  void triangles_tested(uint32_t count) override;

 private:
  RayTree tree_;
  std::vector<int> open_;  // rays begun and not yet ended: traversal events go to the last
};

}  // namespace raystep
