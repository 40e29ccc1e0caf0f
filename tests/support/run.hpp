#pragma once
// Runs a command line and captures what it printed and its exit code (for CLI tests).
#include <string>

namespace raystep::test {

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

RunResult run_command(const std::string& command);

// A word for the shell, in single quotes (paths with spaces stay one word).
inline std::string shell_quote(const std::string& s) { return "'" + s + "'"; }

}  // namespace raystep::test
