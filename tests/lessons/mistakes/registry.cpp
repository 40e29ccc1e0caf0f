// The plug-in's entry point: installs the mistake named by the variant.
#include <cstdio>
#include <cstdlib>

#include "mistakes.hpp"

namespace raystep::mistakes {

std::map<std::string, Install>& registry() {
  static std::map<std::string, Install> r;
  return r;
}

}  // namespace raystep::mistakes

RAYSTEP_PLUG_IN(p) {
  const auto& r = raystep::mistakes::registry();
  const auto it = r.find(raystep_variant ? raystep_variant : "");
  if (it == r.end()) {
    std::fprintf(stderr, "lesson-mistakes: no mistake named \"%s\"; there are:",
                 raystep_variant ? raystep_variant : "");
    for (const auto& [name, install] : r) std::fprintf(stderr, " %s", name.c_str());
    std::fprintf(stderr, "\n");
    std::exit(2);
  }
  it->second(p);
}
