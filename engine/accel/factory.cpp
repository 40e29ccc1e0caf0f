#include "accel/factory.hpp"

#include <stdexcept>

#include "accel/brute_force.hpp"
#include "accel/bvh.hpp"
#include "accel/embree_module.hpp"
#include "accel/sphere_tree.hpp"

namespace raystep {

bool have_embree() {
#ifdef RAYSTEP_HAVE_EMBREE
  return embree_module_loads();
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
      return make_embree_accelerator(scene);
#else
      throw std::runtime_error(
          "this build of raystep has no Embree (install libembree-dev and rebuild)");
#endif
  }
  return nullptr;
}

}  // namespace raystep
