#include "core/loadable_module.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace raystep {

namespace {

namespace fs = std::filesystem;

// The places to try, in order (core/loadable_module.hpp).
std::vector<std::string> candidates(const std::string& file, const char* env_var) {
  std::vector<std::string> paths;
  if (const char* named = std::getenv(env_var); named && *named) paths.push_back(named);
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path bin = program.parent_path();
    paths.push_back((bin / file).string());
    paths.push_back((bin / "../lib" / file).lexically_normal().string());
#ifdef RAYSTEP_MODULE_FROM_BINDIR
    paths.push_back((bin / RAYSTEP_MODULE_FROM_BINDIR / file).lexically_normal().string());
#endif
  }
#ifdef RAYSTEP_MODULE_INSTALL_DIR
  paths.push_back((fs::path(RAYSTEP_MODULE_INSTALL_DIR) / file).string());
#endif
  paths.push_back(file);  // LD_LIBRARY_PATH, the loader's cache
  // ../lib and the installed folder relative to bin are often the same place: try it once.
  std::vector<std::string> once;
  for (const std::string& path : paths)
    if (std::find(once.begin(), once.end(), path) == once.end()) once.push_back(path);
  return once;
}

}  // namespace

LoadedModule load_module(const std::string& file, const char* env_var, const char* symbol,
                         const std::function<bool(void* entry)>& accept,
                         const std::string& rejected) {
  LoadedModule loaded;
  for (const std::string& path : candidates(file, env_var)) {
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
    void* entry = ::dlsym(handle, symbol);
    if (entry == nullptr || !accept(entry)) {
      loaded.failures += "\n  " + path + ": " + rejected;
      ::dlclose(handle);
      continue;
    }
    loaded.entry = entry;  // the handle is never closed: the module stays until the end
    return loaded;
  }
  return loaded;
}

}  // namespace raystep
