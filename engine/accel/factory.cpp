#include "accel/factory.hpp"

#include <stdexcept>

#include "accel/brute_force.hpp"
#include "accel/bvh.hpp"
#include "accel/sphere_tree.hpp"
#ifdef RAYSTEP_HAVE_EMBREE
#include "accel/embree_accelerator.hpp"
#endif

namespace raystep {

bool have_embree() {
#ifdef RAYSTEP_HAVE_EMBREE
  return true;
#else
  return false;
#endif
}

std::unique_ptr<Accelerator> build_accelerator(AccelKind kind, const Scene& scene,
                                               TriangleTest test, bool nearest_first, int threads) {
  switch (kind) {
    case AccelKind::automatic:
    case AccelKind::brute:
      return std::make_unique<BruteForce>(scene, test);
    case AccelKind::spheres:
      return std::make_unique<SphereTree>(scene, test, nearest_first);
    case AccelKind::bvh:
      return std::make_unique<Bvh>(scene, threads);
    case AccelKind::embree:
#ifdef RAYSTEP_HAVE_EMBREE
      return std::make_unique<EmbreeAccelerator>(scene);
#else
      throw std::runtime_error(
          "this build of raystep has no Embree (install libembree-dev and rebuild)");
#endif
  }
  return nullptr;
}

}  // namespace raystep
