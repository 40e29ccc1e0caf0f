#pragma once
// The Embree accelerator (--accel embree) lives in a module, libraystep_embree.so
// (embree_module/), that the engine loads the first time a run asks for it. Linked into every
// program, Embree's library cost each run 1.5 MB of resident memory and its share of the
// dynamic loader's time, for the few runs that use it (docs/experiments.md, section 4: peak
// memory on small scenes).
//
// The module is found as every module of raystep is (core/loadable_module.hpp), the
// environment variable RAYSTEP_EMBREE_MODULE naming it first. Unlike the image module it
// shares C++ types with the engine: it is compiled from this source tree by the same compiler,
// and hands back an Accelerator (accel/accelerator.hpp), whose functions are all inline or
// virtual, so the module needs none of the engine's code.
#include <memory>
#include <string>

namespace raystep {
class Accelerator;
struct Scene;
}  // namespace raystep

extern "C" {

struct RaystepEmbreeModule {
  int interface_version;       // kEmbreeModuleInterface
  const char* embree_version;  // Embree's, as compiled against
  // A new accelerator over `scene` (which must outlive it), or null with the message in
  // `error` when Embree fails.
  raystep::Accelerator* (*make)(const raystep::Scene* scene, char* error, int error_size);
};

// The module's one exported symbol.
const RaystepEmbreeModule* raystep_embree_module(void);

}  // extern "C"

namespace raystep {

inline constexpr int kEmbreeModuleInterface = 1;

// Whether the module can be loaded; loads it the first time.
bool embree_module_loads();

// The Embree accelerator over `scene`. Throws std::runtime_error saying where the module was
// looked for when it cannot be loaded, or what Embree said when it fails.
std::unique_ptr<Accelerator> make_embree_accelerator(const Scene& scene);

}  // namespace raystep
