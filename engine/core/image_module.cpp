#include "core/image_module.hpp"

#include <atomic>
#include <mutex>
#include <stdexcept>

#include "core/loadable_module.hpp"

namespace raystep {

namespace {

constexpr const char* kModuleFile = "libraystep_oiio.so";

struct Loaded {
  const RaystepImageModule* module = nullptr;
  std::string failures;
};

Loaded load() {
  using Entry = const RaystepImageModule* (*)();
  const LoadedModule found = load_module(
      kModuleFile, "RAYSTEP_IMAGE_MODULE", "raystep_image_module",
      [](void* entry) {
        const RaystepImageModule* module = reinterpret_cast<Entry>(entry)();
        return module != nullptr && module->interface_version == kImageModuleInterface;
      },
      "not raystep's image module of interface " + std::to_string(kImageModuleInterface));
  Loaded loaded;
  loaded.failures = found.failures;
  if (found.entry) loaded.module = reinterpret_cast<Entry>(found.entry)();
  return loaded;
}

std::once_flag once;
Loaded loaded;
std::atomic<bool> attempted{false};

}  // namespace

bool image_module_loaded() { return attempted && loaded.module != nullptr; }

const RaystepImageModule& image_module(const std::string& why) {
  std::call_once(once, [] {
    loaded = load();
    attempted = true;
  });
  if (loaded.module == nullptr) {
    throw std::runtime_error(
        why + " needs OpenImageIO, which raystep loads from its module " + kModuleFile +
        " (raystep itself reads and writes PNG, PPM and PFM); the module could not be loaded:" +
        (loaded.failures.empty() ? std::string("\n  it is in none of the places raystep looks "
                                               "(beside the program, ../lib, the installed "
                                               "library folder; or set RAYSTEP_IMAGE_MODULE)")
                                 : loaded.failures));
  }
  return *loaded.module;
}

}  // namespace raystep
