#pragma once
// Running raystep-inspect from a test: it needs an X display (Debian's VTK has no off-screen
// backend), so a window test runs with the display there is, or under xvfb-run, or is skipped.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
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
