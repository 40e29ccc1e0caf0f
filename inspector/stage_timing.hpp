#pragma once
// RAYSTEP_INSPECT_TIMING=1: the inspector prints, on stderr, how long each stage of opening a
// tree took and the process's peak resident memory after it (bench/tree_open.sh reads these
// lines). Off, it costs one getenv at start.
#include <chrono>
#include <string>

namespace raystep {

class StageTiming {
 public:
  StageTiming();
  // Prints "timing: NAME S s (since start T s), peak RSS M MB" when switched on.
  void done(const std::string& name);
  bool on() const { return on_; }

 private:
  bool on_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace raystep
