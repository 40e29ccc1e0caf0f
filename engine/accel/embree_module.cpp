#include "accel/embree_module.hpp"

#include <mutex>
#include <stdexcept>

#include "accel/accelerator.hpp"
#include "core/loadable_module.hpp"

namespace raystep {

namespace {

constexpr const char* kModuleFile = "libraystep_embree.so";

struct Loaded {
  const RaystepEmbreeModule* module = nullptr;
  std::string failures;
};

const Loaded& loaded() {
  static std::once_flag once;
  static Loaded result;
  std::call_once(once, [] {
    using Entry = const RaystepEmbreeModule* (*)();
    const LoadedModule found = load_module(
        kModuleFile, "RAYSTEP_EMBREE_MODULE", "raystep_embree_module",
        [](void* entry) {
          const RaystepEmbreeModule* module = reinterpret_cast<Entry>(entry)();
          return module != nullptr && module->interface_version == kEmbreeModuleInterface;
        },
        "not raystep's Embree module of interface " + std::to_string(kEmbreeModuleInterface));
    result.failures = found.failures;
    if (found.entry) result.module = reinterpret_cast<Entry>(found.entry)();
  });
  return result;
}

}  // namespace

bool embree_module_loads() { return loaded().module != nullptr; }

std::unique_ptr<Accelerator> make_embree_accelerator(const Scene& scene) {
  const Loaded& l = loaded();
  if (l.module == nullptr) {
    throw std::runtime_error(std::string("--accel embree: raystep loads Embree from its module ") +
                             kModuleFile + ", which could not be loaded:" + l.failures);
  }
  char error[512] = "";
  Accelerator* made = l.module->make(&scene, error, sizeof error);
  if (made == nullptr) throw std::runtime_error(std::string("Embree: ") + error);
  return std::unique_ptr<Accelerator>(made);
}

}  // namespace raystep
