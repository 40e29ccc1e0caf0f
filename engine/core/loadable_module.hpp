#pragma once
// The modules raystep loads only when a run needs them (dlopen): libraystep_oiio.so, the image
// formats beyond PNG, PPM and PFM (core/image_module.hpp), and libraystep_embree.so, the Embree
// accelerator (accel/embree_module.hpp). Each pulls in a large library whose loading every run
// would otherwise pay in time and memory, whether it uses it or not.
//
// A module is found, in this order: the file the environment variable `env_var` names; beside
// the running program, or in ../lib from it (the build tree: build/bin and build/lib) or in the
// installed library folder relative to it; the library folder of the installation the engine
// was built for; the dynamic loader's own search path.
#include <functional>
#include <string>

namespace raystep {

struct LoadedModule {
  void* entry = nullptr;  // the value of the module's entry symbol; null when none was loaded
  std::string failures;   // each place tried and why it failed, one "\n  ..." line each
};

// Loads the first module file named `file` found in the places above whose symbol `symbol`
// `accept`s (e.g. its interface version is the engine's); `rejected` says why one was not
// accepted. The module stays loaded until the process ends.
LoadedModule load_module(const std::string& file, const char* env_var, const char* symbol,
                         const std::function<bool(void* entry)>& accept,
                         const std::string& rejected);

}  // namespace raystep
