#include "stage_timing.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace raystep {

namespace {

// Peak resident memory of this process so far, in MB (Linux: VmHWM of /proc/self/status).
long peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6)) / 1024;
  }
  return -1;
}

}  // namespace

StageTiming::StageTiming() {
  const char* v = std::getenv("RAYSTEP_INSPECT_TIMING");
  on_ = v != nullptr && std::strcmp(v, "") != 0 && std::strcmp(v, "0") != 0;
  start_ = last_ = std::chrono::steady_clock::now();
}

void StageTiming::done(const std::string& name) {
  if (!on_) return;
  const auto now = std::chrono::steady_clock::now();
  const double stage = std::chrono::duration<double>(now - last_).count();
  const double total = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "timing: %-12s %6.3f s (since start %6.3f s), peak RSS %ld MB\n",
               name.c_str(), stage, total, peak_rss_mb());
  last_ = now;
}

}  // namespace raystep
