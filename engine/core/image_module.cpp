#include "core/image_module.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace raystep {

namespace {

namespace fs = std::filesystem;

constexpr const char* kModuleFile = "libraystep_oiio.so";

// The places to try, in order (core/image_module.hpp).
std::vector<std::string> candidates() {
  std::vector<std::string> paths;
  if (const char* named = std::getenv("RAYSTEP_IMAGE_MODULE"); named && *named) {
    paths.push_back(named);
  }
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path bin = program.parent_path();
    paths.push_back((bin / kModuleFile).string());
    paths.push_back((bin / "../lib" / kModuleFile).lexically_normal().string());
#ifdef RAYSTEP_MODULE_FROM_BINDIR
    paths.push_back((bin / RAYSTEP_MODULE_FROM_BINDIR / kModuleFile).lexically_normal().string());
#endif
  }
#ifdef RAYSTEP_MODULE_INSTALL_DIR
  paths.push_back((fs::path(RAYSTEP_MODULE_INSTALL_DIR) / kModuleFile).string());
#endif
  paths.push_back(kModuleFile);  // LD_LIBRARY_PATH, the loader's cache
  // ../lib and the installed folder relative to bin are often the same place: try it once.
  std::vector<std::string> once;
  for (const std::string& path : paths)
    if (std::find(once.begin(), once.end(), path) == once.end()) once.push_back(path);
  return once;
}

struct Loaded {
  const RaystepImageModule* module = nullptr;
  std::string failures;
};

Loaded load() {
  Loaded loaded;
  for (const std::string& path : candidates()) {
    // A path that does not exist is not worth a dlopen, except the bare name, which the
    // loader looks up itself.
    std::error_code error;
    if (path.find('/') != std::string::npos && !fs::exists(path, error)) {
      loaded.failures += "\n  " + path + ": no such file";
      continue;
    }
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      loaded.failures += "\n  " + std::string(why ? why : path + ": cannot be loaded");
      continue;
    }
    using Entry = const RaystepImageModule* (*)();
    auto entry = reinterpret_cast<Entry>(::dlsym(handle, "raystep_image_module"));
    const RaystepImageModule* module = entry ? entry() : nullptr;
    if (module == nullptr || module->interface_version != kImageModuleInterface) {
      loaded.failures += "\n  " + path + ": not raystep's image module of interface " +
                         std::to_string(kImageModuleInterface);
      ::dlclose(handle);
      continue;
    }
    loaded.module = module;  // kept loaded until the process ends
    return loaded;
  }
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
