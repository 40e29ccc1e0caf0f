#pragma once
// The subcommands of raystep-bench (bench/README.md).
#include <string>

namespace raystep::bench {

struct Options {
  std::string out;       // results folder (bench/results)
  bool quick = false;    // fewer repeats and smaller sizes: a smoke test, not a measurement
  std::string raystep;   // the raystep program (render and compare benchmarks)
  std::string exporter;  // raystep-pov-export (compare finds raystep-tachyon-export beside it)
  std::string only;      // experiments: run only this one (1, 2 or 3)
};

int run_throughput(const Options& options);
int run_render(const Options& options);
int run_compare(const Options& options);
int run_experiments(const Options& options);
int run_plug_in_overhead(const Options& options);
int run_live(const Options& options);
int run_tree(const std::string& scene_path);
int run_probe(const std::string& accel, const std::string& kind, double seconds);

}  // namespace raystep::bench
