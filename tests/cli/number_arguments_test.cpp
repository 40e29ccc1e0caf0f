// Numbers on the command line: a value too large for an int must not wrap around
// into another, valid-looking pixel, and `nan` must not slip through a range check (every
// comparison with NaN is false, so `x < min || x > max` lets it pass).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/inspector.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

const std::string kScene = "lessons/01-primary-rays/scene.json";  // 320x240

std::string raystep_command(const std::string& words) {
  return test::shell_quote(test::bin_path("raystep")) + " " + words;
}

TEST(number_arguments, pixel_beyond_int_range_is_refused_not_wrapped) {
  const std::string dir = test::output_dir("number_arguments_pixel");
  const std::string scene = test::source_path(kScene);
  // 4294967297 is 2^32 + 1: read into an int it became 1, and pixel 1,5 was traced.
  for (const std::string& pixel : {"4294967297,5", "5,4294967297", "99999999999999999999999,0"}) {
    SCOPED_TRACE(pixel);
    const auto r = test::run_command(
        raystep_command("trace " + scene + " --pixel " + pixel + " -o " + dir + "/t.json"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--pixel"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(dir)) << r.output;
  }
}

TEST(number_arguments, large_pixel_is_printed_as_given) {
  const std::string dir = test::output_dir("number_arguments_print");
  const auto r = test::run_command(raystep_command("trace " + test::source_path(kScene) +
                                                   " --pixel 2147483648,0 -o " + dir + "/t.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("found 2147483648,0"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("-2147483648"), std::string::npos) << r.output;
}

TEST(number_arguments, region_beyond_int_range_is_refused) {
  const std::string dir = test::output_dir("number_arguments_region");
  const auto r = test::run_command(raystep_command(
      "trace " + test::source_path(kScene) + " --region 4294967297,0,2,2 -o " + dir + "/t.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--region"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(number_arguments, nan_and_infinity_fail_every_range_check) {
  const std::string dir = test::output_dir("number_arguments_nan");
  const std::string scene = test::source_path(kScene);
  const std::vector<std::string> options = {
      "--scale", "--rotate-x",   "--rotate-y", "--rotate-z",     "--turn-right",     "--turn-up",
      "--roll",  "--move-right", "--move-up",  "--move-forward", "--screen-distance"};
  for (const auto& option : options) {
    for (const std::string& value : {"nan", option == "--scale" ? "-NaN" : "inf"}) {
      SCOPED_TRACE(option + " " + value);
      const auto r = test::run_command(raystep_command("render " + scene + " " + option + " " +
                                                       value + " -q -o " + dir +
                                                       "/a.png --save-scene " + dir + "/s.json"));
      EXPECT_EQ(r.exit_code, 2) << r.output;
      EXPECT_NE(r.output.find(option), std::string::npos) << r.output;
      EXPECT_TRUE(fs::is_empty(dir)) << r.output;
    }
  }
  for (const std::string& value : {"nan,0,0", "0,nan,0", "0,0,nan"}) {
    SCOPED_TRACE(value);
    const auto r =
        test::run_command(raystep_command("render " + scene + " --translate " + value + " -q -o " +
                                          dir + "/a.png --save-scene " + dir + "/s.json"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--translate"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(dir));
  }
}

// The inspector reads its numbers the same way; these errors come before it needs a display.
TEST(number_arguments, inspector_size_and_trace_pixel_do_not_wrap) {
  REQUIRE_INSPECTOR();
  const std::string dir = test::output_dir("number_arguments_inspector");
  const std::string tree = dir + "/t.json";
  const auto traced = test::run_command(
      raystep_command("trace " + test::source_path(kScene) + " --pixel 1,1 -o " + tree));
  ASSERT_EQ(traced.exit_code, 0) << traced.output;
  const std::string inspect = test::inspect_program() + " " + tree + " --export-vtp " + dir + "/v";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--size 4294968576x800", "--size"},   // 2^32 + 1280: was 1280x800
      {"--size 1280x4294968096", "--size"},  // 2^32 + 800
      {"--trace-pixel 4294967297,5", "--trace-pixel"},
      {"--trace-pixel 2147483648,0", "2147483648,0"},
      {"--select 4294967296", "--select"},  // 2^32: was ray 0
      {"--opacity nan", "--opacity"},
      {"--click-at nan,5", "--click-at"},
  };
  for (const auto& [words, expected] : cases) {
    SCOPED_TRACE(words);
    const auto r = test::run_command(inspect + " " + words);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("-2147483648"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace raystep
