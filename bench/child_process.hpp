#pragma once
// Running another program as a whole process and measuring it, for the benchmarks that put
// raystep beside POV-Ray and Tachyon (bench/README.md, "render" and "compare"): wall time from
// spawn to exit, the CPU time the child used (user + system), and its peak resident set.
#include <string>
#include <vector>

namespace raystep::bench {

struct ChildRun {
  int exit_code = -1;  // -1: killed by a signal; 127: could not be started
  double wall_s = 0;
  double cpu_s = 0;
  double max_rss_mb = 0;
  std::string output;  // its stdout and stderr, as written to the log file
};

// Runs argv (argv[0] is looked up on PATH) in the folder `cwd`, stdout and stderr into the
// file `log`, and waits for it. It is started through raystep-bench-spawn (beside this
// program, bench/spawn_measured.cpp), which measures it: see there why.
ChildRun run_child(const std::vector<std::string>& argv, const std::string& cwd,
                   const std::string& log);

// Whether `program` is an executable file in a folder of PATH.
bool on_path(const std::string& program);

}  // namespace raystep::bench
