#include "core/version.hpp"

#include <oneapi/tbb/version.h>

#include <algorithm>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#ifdef RAYSTEP_HAVE_EMBREE
#include <embree3/rtcore_config.h>
#endif

#ifndef RAYSTEP_VERSION
#error "RAYSTEP_VERSION comes from the project VERSION in CMakeLists.txt (engine/CMakeLists.txt)"
#endif

namespace raystep {

namespace {

std::string dotted(unsigned major, unsigned minor, unsigned patch) {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

}  // namespace

const char* raystep_version() { return RAYSTEP_VERSION; }

std::vector<std::pair<std::string, std::string>> engine_library_versions() {
  std::vector<std::pair<std::string, std::string>> v = {
      {"OpenImageIO", RAYSTEP_OIIO_VERSION " (loaded on demand)"},
      {"assimp", RAYSTEP_ASSIMP_VERSION " (in raystep-mesh-import)"},
      {"TBB", dotted(TBB_VERSION_MAJOR, TBB_VERSION_MINOR, TBB_VERSION_PATCH)},
  };
#ifdef RAYSTEP_HAVE_EMBREE
  v.push_back({"Embree", RTC_VERSION_STRING " (loaded on demand)"});
#endif
  v.push_back({"nlohmann-json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                       NLOHMANN_JSON_VERSION_PATCH)});
  // GLM counts 0.9.9.8 as major 0, minor 9, patch 9, revision 8.
  v.push_back({"GLM", dotted(GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH) + "." +
                          std::to_string(GLM_VERSION_REVISION)});
  return v;
}

std::string version_text(const std::string& program,
                         const std::vector<std::pair<std::string, std::string>>& extra) {
  std::vector<std::pair<std::string, std::string>> all = engine_library_versions();
  all.insert(all.end(), extra.begin(), extra.end());
  size_t widest = 0;
  for (const auto& [name, version] : all) widest = std::max(widest, name.size());
  std::string text = program + " " + raystep_version();
  for (const auto& [name, version] : all) {
    text += "\n  " + name + std::string(widest - name.size() + 2, ' ') + version;
  }
  return text;
}

}  // namespace raystep
