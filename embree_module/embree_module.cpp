// The module's entry (accel/embree_module.hpp): a table with the one thing the engine asks of
// it, an Embree accelerator over a scene.
#include "accel/embree_module.hpp"

#include <embree3/rtcore_config.h>

#include <cstdio>
#include <exception>

#include "embree_accelerator.hpp"

namespace {

raystep::Accelerator* make(const raystep::Scene* scene, char* error, int error_size) {
  try {
    return new raystep::EmbreeAccelerator(*scene);
  } catch (const std::exception& e) {
    std::snprintf(error, static_cast<size_t>(error_size), "%s", e.what());
    return nullptr;
  }
}

const RaystepEmbreeModule kModule = {raystep::kEmbreeModuleInterface, RTC_VERSION_STRING, make};

}  // namespace

extern "C" __attribute__((visibility("default"))) const RaystepEmbreeModule* raystep_embree_module(
    void) {
  return &kModule;
}
