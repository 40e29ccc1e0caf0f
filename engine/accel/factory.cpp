#include "accel/factory.hpp"

#include <stdexcept>

#include "accel/brute_force.hpp"

namespace raystep {

bool have_embree() { return false; }

std::unique_ptr<Accelerator> build_accelerator(AccelKind kind, const Scene& scene, TriangleTest test,
                                               bool /*nearest_first*/) {
  switch (kind) {
    case AccelKind::automatic:
    case AccelKind::brute: return std::make_unique<BruteForce>(scene, test);
    default: return std::make_unique<BruteForce>(scene, test);
  }
}

}  // namespace raystep
