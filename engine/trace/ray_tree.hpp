#pragma once
// The ray-tree recorder: it watches the tracer follow one pixel (RayObserver) and keeps every
// ray it cast -- primary, reflected, refracted, shadow -- with its frame, hit, coefficients,
// light terms and the bounding spheres it tested. Written out by ray_tree_json.hpp; drawn by
// the inspector. Plain data: no JSON here.
#include <cstdint>
#include <optional>
#include <vector>

#include "render/ray_observer.hpp"

namespace raystep {

// One bounding sphere a ray tested: the sphere tree's node and whether the ray hit it. A ray
// at stage hierarchies tests some 150, so a 64x64 region with --aa holds tens of millions:
// packed in 4 bytes (an id below 2^31, as every index of the file is) rather than the 8 of a
// pair. Read as a pair is: `.first`, `.second`, `const auto& [id, hit]`.
struct SphereTest {
  uint32_t first : 31;  // the node's id
  bool second : 1;      // hit?
  friend bool operator==(const SphereTest&, const SphereTest&) = default;
};
static_assert(sizeof(SphereTest) == 4);

struct RayNode {
  int id = 0;
  RayStart start;
  std::optional<SurfaceRecord> surface;
  std::optional<SecondaryRecord> secondary;
  std::vector<LightRecord> lights;
  std::vector<SphereTest> spheres_tested;  // in the order tested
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
