// raystep-mpi run as a program under mpirun (docs/distributed.md): three ranks make
// the same bits as one raystep process, a rank that dies fails the run cleanly, and bad input
// is reported once. Skipped, saying why, when mpirun or raystep-mpi is absent.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/image.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;
using test::shell_quote;

using test::read_all;

bool mpirun_present() { return test::run_command("command -v mpirun").exit_code == 0; }

// mpirun with three ranks on this two-core machine. A timeout guards every run: a hang fails
// the test (exit 124) instead of the suite.
std::string mpirun3() {
  std::string cmd = "timeout 120 mpirun --oversubscribe -n 3";
  if (::geteuid() == 0) cmd += " --allow-run-as-root";
  return cmd + " " + shell_quote(test::bin_path("raystep-mpi"));
}
std::string raystep() { return shell_quote(test::bin_path("raystep")); }

#define SKIP_WITHOUT_MPI()                                                                     \
  do {                                                                                         \
    if (!fs::exists(test::bin_path("raystep-mpi")))                                            \
      GTEST_SKIP()                                                                             \
          << "raystep-mpi is not built (CMake found no MPI, RAYSTEP_BUILD_MPI is "             \
             "OFF, or this is a sanitizer build): apt-get install openmpi-bin libopenmpi-dev"; \
    if (!mpirun_present()) GTEST_SKIP() << "no mpirun on PATH: apt-get install openmpi-bin";   \
  } while (0)

// How many times `needle` occurs in `text`.
int occurrences(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(MpiRender, ShowcaseFloatsAreThoseOfOneProcess) {
  SKIP_WITHOUT_MPI();
  const std::string dir = test::output_dir("mpi-render-showcase");
  const std::string args = " render " + shell_quote(test::source_path("scenes/showcase.json")) +
                           " --width 160 --height 120 --aa -q -o ";
  const auto one = test::run_command(raystep() + args + shell_quote(dir + "/one.exr"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto three = test::run_command(mpirun3() + args + shell_quote(dir + "/three.exr"));
  ASSERT_EQ(three.exit_code, 0) << three.output;
  const Image a = read_image(dir + "/one.exr"), b = read_image(dir + "/three.exr");
  ASSERT_EQ(a.width(), 160);
  ASSERT_EQ(b.height(), 120);
  // Every float, bit for bit (== on floats: no NaN can be in a finished image).
  EXPECT_TRUE(a.data() == b.data());
  // And not trivially: the picture has light in it.
  float sum = 0;
  for (float v : b.data()) sum += v;
  EXPECT_GT(sum, 100.0f);
}

TEST(MpiRender, LessonSceneFramesAreThoseOfOneProcess) {
  SKIP_WITHOUT_MPI();
  const std::string dir = test::output_dir("mpi-render-lesson-frames");
  // The sphere tree of lesson 7, at a size whose tiles do not fit the image evenly, as a
  // sequence of two frames (the scene built again for the second on every rank).
  const std::string args =
      " render " + shell_quote(test::source_path("lessons/07-hierarchies/scene.json")) +
      " --stage hierarchies --width 150 --height 100 --turn-right 3 --frames 2 -q -o ";
  const auto one = test::run_command(raystep() + args + shell_quote(dir + "/one.png"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto three = test::run_command(mpirun3() + args + shell_quote(dir + "/three.png"));
  ASSERT_EQ(three.exit_code, 0) << three.output;
  for (const char* k : {"_0001.png", "_0002.png"}) {
    const std::string a = read_all(dir + "/one" + k), b = read_all(dir + "/three" + k);
    ASSERT_GT(a.size(), 1000u) << k;
    EXPECT_TRUE(a == b) << "the PNGs " << k << " differ";
  }
}

TEST(MpiTrace, RegionTreeIsThatOfOneProcess) {
  SKIP_WITHOUT_MPI();
  const std::string dir = test::output_dir("mpi-trace-region");
  // The sphere tree, so that the spheres each ray tested travel between the ranks too.
  const std::string args = " trace " + shell_quote(test::source_path("scenes/showcase.json")) +
                           " --width 160 --height 120 --aa --accel spheres"
                           " --region 60,40,71,47 -o ";
  const auto one = test::run_command(raystep() + args + shell_quote(dir + "/one.json"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto three = test::run_command(mpirun3() + args + shell_quote(dir + "/three.json"));
  ASSERT_EQ(three.exit_code, 0) << three.output;
  auto a = nlohmann::json::parse(read_all(dir + "/one.json"));
  auto b = nlohmann::json::parse(read_all(dir + "/three.json"));
  // The command that made each file differs (raystep, raystep-mpi, -o); nothing else may.
  a.erase("command");
  b.erase("command");
  ASSERT_EQ(a["pixels"].size(), 96u);
  ASSERT_GT(a["spheres"].size(), 0u);
  EXPECT_TRUE(a == b) << "the ray trees differ";
}

TEST(MpiFailure, ARankThatDiesFailsTheRunWithNoImage) {
  SKIP_WITHOUT_MPI();
  const std::string dir = test::output_dir("mpi-dying-rank");
  // Rank 1 aborts after its first tile, before sending it: rank 0 can never finish the image.
  const auto r =
      test::run_command("RAYSTEP_MPI_TEST_ABORT_RANK=1 " + mpirun3() + " render " +
                        shell_quote(test::source_path("scenes/showcase.json")) +
                        " --width 160 --height 120 -q -o " + shell_quote(dir + "/out.png"));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.exit_code, 124) << "the run hung until timeout killed it:\n" << r.output;
  // No image, and no temporary file either: the folder is as empty as before.
  EXPECT_TRUE(fs::is_empty(dir)) << r.output;
}

TEST(MpiFailure, BadSceneIsReportedOnceByRankZero) {
  SKIP_WITHOUT_MPI();
  const std::string dir = test::output_dir("mpi-bad-scene");
  std::ofstream(dir + "/bad.json") << R"({ "format": "raystep-scene" })";
  const auto r = test::run_command(mpirun3() + " render " + shell_quote(dir + "/bad.json") +
                                   " -o " + shell_quote(dir + "/out.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(occurrences(r.output, "expected a member \"version\""), 1) << r.output;
  EXPECT_EQ(occurrences(r.output, "error: "), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/out.png"));
}

TEST(MpiFailure, BadOptionIsReportedOnce) {
  SKIP_WITHOUT_MPI();
  const std::string dir = test::output_dir("mpi-bad-option");
  const auto r = test::run_command(mpirun3() + " render " +
                                   shell_quote(test::source_path("scenes/showcase.json")) +
                                   " --dpth 3 -o " + shell_quote(dir + "/out.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(occurrences(r.output, "did you mean --depth?"), 1) << r.output;
  EXPECT_TRUE(fs::is_empty(dir)) << r.output;
}

}  // namespace
}  // namespace raystep
