#pragma once
// One interface for every way of finding what a ray hits (lesson 7): brute force, the
// original's hierarchy of bounding spheres, a SAH BVH, and Embree. Each answers two questions:
//   nearest  - the closest triangle the ray hits (primary and secondary rays);
//   all_hits - every triangle on a segment (shadow feelers, which must multiply the
//              transmission of each transparent blocker, SPEC 5).
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "accel/accel_kind.hpp"
#include "core/frame.hpp"
#include "core/ray.hpp"

namespace raystep {

struct Scene;

// Which ray-triangle test a brute-force or sphere-tree search uses (lessons 1 and 2).
enum class TriangleTest {
  world,       // Moller-Trumbore in world space (stage primary)
  frame,       // the coursework's 2-D test in the ray frame (stage frames and later)
  watertight,  // the sheared form of the same 2-D test
  student,     // the frame test of a student's lesson 2, plugged in (plugins/plug_ins.hpp)
};

struct RayQuery {
  Ray ray;      // in world space, unit direction
  Frame frame;  // the ray's own frame: frame.apply_point sends ray.origin to 0, ray.direction to +Z
  double t_max = std::numeric_limits<double>::infinity();
};

struct Hit {
  double t = 0.0;
  double u = 0.0, v = 0.0;  // barycentric: P = (1 - u - v) A + u B + v C
  uint32_t triangle = 0;
};

// Told what a search looked at: the ray tree records, and the inspector draws, the spheres a
// ray tested.
class TraversalObserver {
 public:
  virtual ~TraversalObserver() = default;
  virtual void sphere_tested(uint32_t node, bool hit) = 0;
  virtual void triangles_tested(uint32_t count) = 0;
};

// Counters any search keeps (cheap: two increments), summed by the renderer for statistics.
struct TraversalCounts {
  uint64_t nodes = 0;      // bounding volumes tested
  uint64_t triangles = 0;  // triangle tests
};

class Accelerator {
 public:
  virtual ~Accelerator() = default;
  virtual std::string name() const = 0;  // its AccelKind's name (accel/accel_kind.hpp)

  // The engine's triangle test this search confirms its hits with, when it uses one of them:
  // the tracer then needs no second test to make the hit exact. Embree has its own.
  virtual std::optional<TriangleTest> triangle_test() const { return std::nullopt; }

  virtual std::optional<Hit> nearest(const RayQuery& query, TraversalCounts& counts,
                                     TraversalObserver* observer = nullptr) const = 0;

  // Calls visit for each hit with 0 < t < t_max, in no particular order, until it returns false.
  virtual void all_hits(const RayQuery& query, const std::function<bool(const Hit&)>& visit,
                        TraversalCounts& counts, TraversalObserver* observer = nullptr) const = 0;
};

}  // namespace raystep
