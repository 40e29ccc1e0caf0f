#pragma once
// The progress bar on stderr: shown only when stderr is a terminal, not with --quiet, and only
// once a render has run for a second (short renders stay silent).
#include <chrono>
#include <string>

#include "render/tracer.hpp"

namespace raystep::cli {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled);
  void update(int rows_done, int rows_total, uint64_t rays_so_far);
  void finish();  // clears the bar's line

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

// "rendered 320x240 in 0.41 s with bvh: 76800 primary, 0 reflected, 0 refracted, 0 shadow rays, 0.19 Mrays/s"
std::string render_summary(int width, int height, double seconds, const RayCounts& counts,
                           const std::string& accel);

}  // namespace raystep::cli
