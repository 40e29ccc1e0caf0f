// raystep render --frames K (cli/frame_sequence.hpp): K numbered images along the path the
// moves make, frame k with the moves applied k times.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "frame_sequence.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;
using test::shell_quote;

using test::read_all;

TEST(FramePath, NumberGoesBeforeTheExtension) {
  EXPECT_EQ(cli::frame_path("out/anim.png", 1), "out/anim_0001.png");
  EXPECT_EQ(cli::frame_path("a.b/shot.exr", 42), "a.b/shot_0042.exr");
  EXPECT_EQ(cli::frame_path("frame.tif", 9999), "frame_9999.tif");
}

TEST(Frames, FrameOneIsTheImageWithoutFramesAndEachLaterFrameMovesOnce) {
  const std::string dir = test::output_dir("render-frames");
  const std::string raystep = shell_quote(test::bin_path("raystep"));
  const std::string args = " render " +
                           shell_quote(test::source_path("lessons/06-shadows/scene.json")) +
                           " --width 80 --height 60 --turn-right 4 -q -o ";
  const auto seq = test::run_command(raystep + args + shell_quote(dir + "/f.png") + " --frames 3");
  ASSERT_EQ(seq.exit_code, 0) << seq.output;
  // stdout names each frame as it is written.
  EXPECT_NE(seq.output.find(dir + "/f_0003.png"), std::string::npos) << seq.output;
  const auto one = test::run_command(raystep + args + shell_quote(dir + "/single.png"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_FALSE(fs::exists(dir + "/f.png"));
  EXPECT_FALSE(fs::exists(dir + "/f_0004.png"));
  const std::string f1 = read_all(dir + "/f_0001.png"), f2 = read_all(dir + "/f_0002.png"),
                    f3 = read_all(dir + "/f_0003.png");
  ASSERT_GT(f1.size(), 500u);
  EXPECT_TRUE(f1 == read_all(dir + "/single.png"));
  EXPECT_NE(f1, f2);
  EXPECT_NE(f2, f3);
}

TEST(Frames, ABadFrameCountIsBadInput) {
  const std::string dir = test::output_dir("render-frames-bad");
  const auto r = test::run_command(shell_quote(test::bin_path("raystep")) + " render " +
                                   shell_quote(test::source_path("lessons/06-shadows/scene.json")) +
                                   " --frames 0 -o " + shell_quote(dir + "/f.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--frames"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace raystep
