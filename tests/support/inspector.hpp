#pragma once
// Running raystep-inspect from a test: it needs an X display (Debian's VTK has no off-screen
// backend), so a window test runs with the display there is, or under xvfb-run, or is skipped.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep::test {

inline std::string inspect_program() { return shell_quote(bin_path("raystep-inspect")); }
inline bool inspector_built() { return std::filesystem::exists(bin_path("raystep-inspect")); }

// "" when there is a display; "xvfb-run -a " when there is none but xvfb-run is installed;
// "none" when neither.
inline std::string display_prefix() {
  const char* d = std::getenv("DISPLAY");
  if (d && *d) return "";
  if (std::system("command -v xvfb-run > /dev/null 2>&1") == 0) return "xvfb-run -a ";
  return "none";
}

// The keys a window's help names (--press h --print-panel): after the blank line that ends the
// mouse's rows, each row's label is what comes before its first run of two spaces; a row that
// starts with spaces carries on the one before.
inline std::set<std::string> keys_in_help(const std::string& output) {
  const std::string help = output.substr(output.find("--- help\n"));
  std::set<std::string> keys;
  std::istringstream lines(help.substr(help.rfind("\n\n") + 2));
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == ' ') continue;
    keys.insert(line.substr(0, line.find("  ")));
  }
  return keys;
}

// The keys a page's table names under its heading `section` ("## Keys"): the rows whose first
// cell is one `code` span.
inline std::set<std::string> keys_in_docs(const std::string& page, const std::string& section) {
  std::ifstream docs(source_path(page));
  std::set<std::string> keys;
  const std::regex row("^\\| `([^`]+)` \\|");
  bool in_keys = false;
  for (std::string line; std::getline(docs, line);) {
    if (line.rfind("## ", 0) == 0) in_keys = line == section;
    std::smatch m;
    if (in_keys && std::regex_search(line, m, row)) keys.insert(m[1]);
  }
  return keys;
}

}  // namespace raystep::test

#define REQUIRE_INSPECTOR()                                                      \
  do {                                                                           \
    if (!raystep::test::inspector_built())                                       \
      GTEST_SKIP() << "raystep-inspect not built (RAYSTEP_BUILD_INSPECTOR=OFF)"; \
  } while (0)
#define REQUIRE_DISPLAY()                                                                          \
  do {                                                                                             \
    REQUIRE_INSPECTOR();                                                                           \
    if (raystep::test::display_prefix() == "none") GTEST_SKIP() << "no X display and no xvfb-run"; \
  } while (0)
