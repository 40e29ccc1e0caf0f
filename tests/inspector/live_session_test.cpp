// raystep-inspect --live end to end (docs/live.md), run as a program under a display (xvfb-run
// when there is none): the headless hooks replay what a student does with the keys, and the
// results are checked against raystep's own commands -- the image against `raystep render` with
// the same moves as flags, the saved scene against a render of it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "core/image.hpp"
#include "support/inspector.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

using test::bin_path;
using test::run_command;
using test::shell_quote;
using test::source_path;

std::string folder() {
  return test::output_dir(std::string("Live.") +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

test::RunResult live(const std::string& scene, const std::string& args) {
  return run_command(test::display_prefix() + test::inspect_program() + " --live " +
                     shell_quote(source_path(scene)) + " " + args);
}

test::RunResult render(const std::string& scene, const std::string& args) {
  return run_command(shell_quote(bin_path("raystep")) + " render " + shell_quote(scene) + " -q " +
                     args);
}

// The largest difference of two 8-bit images, in codes (256 when their sizes differ).
int largest_code_difference(const std::string& a, const std::string& b) {
  const Image x = read_image_codes(a), y = read_image_codes(b);
  if (x.width() != y.width() || x.height() != y.height()) return 256;
  double largest = 0;
  for (int j = 0; j < x.height(); ++j)
    for (int i = 0; i < x.width(); ++i)
      for (int k = 0; k < 3; ++k)
        largest = std::max(largest, std::abs(double(x.at(i, j)[k]) - y.at(i, j)[k]) * 255.0);
  return static_cast<int>(std::lround(largest));
}

// The distance step the status line shows ("step 5 deg, x1.1, 0.25  ...").
double distance_step(const std::string& output) {
  std::smatch m;
  const std::regex step("step ([0-9.e+-]+) deg, x([0-9.e+-]+), ([0-9.e+-]+)");
  EXPECT_TRUE(std::regex_search(output, m, step)) << output;
  return m.empty() ? 0.0 : std::stod(m[3]);
}

TEST(Live, KeysGiveTheImageOfRenderWithTheSameMovesAsFlags) {
  REQUIRE_DISPLAY();
  const std::string dir = folder();
  const std::string scene = "lessons/07-hierarchies/scene.json";
  const auto r = live(scene,
                      "--print-panel --press Right --press Right --press Up --press w --press w "
                      "--press y --press 6 --save-image " +
                          shell_quote(dir + "/live.png") + " --save-scene " +
                          shell_quote(dir + "/moved.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double d = distance_step(r.output);
  ASSERT_GT(d, 0);
  // The same moves as flags, each the sum of its presses.
  char moves[256];
  std::snprintf(moves, sizeof moves,
                "--turn-right 10 --turn-up 5 --move-forward %.17g --rotate-y 5 --translate "
                "%.17g,0,0",
                2 * d, d);
  const auto flags =
      render(source_path(scene), std::string(moves) + " -o " + shell_quote(dir + "/flags.png"));
  ASSERT_EQ(flags.exit_code, 0) << flags.output;
  EXPECT_LE(largest_code_difference(dir + "/live.png", dir + "/flags.png"), 1);

  // The saved scene renders to the same image, and saved again by raystep it is the same file.
  const auto saved =
      render(dir + "/moved.json", "-o " + shell_quote(dir + "/saved.png") + " --save-scene " +
                                      shell_quote(dir + "/again.json"));
  ASSERT_EQ(saved.exit_code, 0) << saved.output;
  EXPECT_EQ(test::read_all(dir + "/moved.json"), test::read_all(dir + "/again.json"));
  EXPECT_LE(largest_code_difference(dir + "/live.png", dir + "/saved.png"), 1);
}

// Keys pressed faster than the render: each cancels the render before it (the worker's cancel
// flag), and the image at the end is the image of the same keys pressed one by one.
TEST(Live, AKeyCancelsTheRenderRunningAndTheLastImageIsTheSame) {
  REQUIRE_DISPLAY();
  const std::string dir = folder();
  const std::string scene = "lessons/06-shadows/scene.json";
  const auto fast =
      live(scene, "--burst Right,Right,Up,w,y,6 --save-image " + shell_quote(dir + "/fast.png"));
  ASSERT_EQ(fast.exit_code, 0) << fast.output;
  std::smatch m;
  const std::regex cancelled("burst of 6 keys: ([0-9]+) renders cancelled");
  ASSERT_TRUE(std::regex_search(fast.output, m, cancelled)) << fast.output;
  // Six keys, six renders started back to back: the first five can only end cancelled, unless
  // one finished between two key presses (microseconds apart), which a 320x240 shadows render
  // cannot.
  EXPECT_GE(std::stoi(m[1]), 1) << fast.output;
  const auto slow = live(scene,
                         "--press Right --press Right --press Up --press w --press y "
                         "--press 6 --save-image " +
                             shell_quote(dir + "/slow.png"));
  ASSERT_EQ(slow.exit_code, 0) << slow.output;
  EXPECT_EQ(test::read_all(dir + "/fast.png"), test::read_all(dir + "/slow.png"));
}

TEST(Live, OptionKeysGiveTheImageOfRenderWithTheSameOptions) {
  REQUIRE_DISPLAY();
  const std::string dir = folder();
  const std::string scene = "lessons/04-refraction/scene.json";
  // Stage refraction (three steps from primary), the simple transparency, depth 3, anti-aliasing.
  const auto r = live(scene,
                      "--stage primary --press Next --press Next --press Next --press t "
                      "--press E --press E --press A --print-panel --save-image " +
                          shell_quote(dir + "/live.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stage refraction  depth 3  aa on"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("transparency simple"), std::string::npos) << r.output;
  const auto flags = render(source_path(scene),
                            "--stage refraction --transparency simple --depth 3 "
                            "--aa -o " +
                                shell_quote(dir + "/flags.png"));
  ASSERT_EQ(flags.exit_code, 0) << flags.output;
  EXPECT_LE(largest_code_difference(dir + "/live.png", dir + "/flags.png"), 1);
}

// The acceptance session of docs/live.md: a lesson's scene opened at stage primary, the camera
// turned, the light's intensity stepped down (a key, then a drag), the stages stepped to shadows, a
// pixel clicked (its tree shown by the inspector), the scene saved -- all by keys and one click.
TEST(Live, AStudentsSessionReplayed) {
  REQUIRE_DISPLAY();
  const std::string dir = folder();
  const std::string scene = "lessons/01-primary-rays/scene.json";
  std::string stages;
  for (int i = 0; i < 5; ++i) stages += " --press Next";  // primary -> shadows
  const auto r =
      live(scene, "--stage primary --size 640x480 --press Left --press minus --drag 320,300,12" +
                      stages + " --click-at 320,300 --print-panel --save-scene " +
                      shell_quote(dir + "/session.json") + " --save-image " +
                      shell_quote(dir + "/session.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The click: the pixel under the window's point (the 320x240 image fills 640x480 twice over).
  EXPECT_NE(r.output.find("traced pixel 160,150: "), std::string::npos) << r.output;
  // The inspector showed its tree: its panel, with the stage the pixel was traced at.
  EXPECT_NE(r.output.find("--- panel\npixel 160,150 of "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("   stage shadows, depth 5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("> intensity: (0.8, 0.8, 0.8)"), std::string::npos) << r.output;

  // The saved scene holds the edit and the turn, and renders to the image the window showed.
  nlohmann::json saved;
  std::ifstream(dir + "/session.json") >> saved;
  const auto& intensity = saved["lights"][0]["intensity"];
  EXPECT_NEAR(intensity[0].get<double>(), 0.8, 1e-12);
  EXPECT_NEAR(intensity[2].get<double>(), 0.8, 1e-12);
  const auto again =
      render(dir + "/session.json", "--stage shadows -o " + shell_quote(dir + "/again.png"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_LE(largest_code_difference(dir + "/session.png", dir + "/again.png"), 1);
  const auto unturned = render(source_path(scene), "-o " + shell_quote(dir + "/unturned.png"));
  EXPECT_GT(largest_code_difference(dir + "/session.png", dir + "/unturned.png"), 1);
}

TEST(Live, LightsAreAddedEditedAndDeleted) {
  REQUIRE_DISPLAY();
  const std::string dir = folder();
  // Lesson 2 has no light: Insert adds one at the origin, intensity 1; its type steps to spot.
  const auto r = live("lessons/02-local-frames/scene.json",
                      "--press Insert --press n --press plus --press l --print-panel "
                      "--save-scene " +
                          shell_quote(dir + "/one.json") + " --press Delete --print-panel");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("light 1 of 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("> type: spot"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lights: none"), std::string::npos) << r.output;
  nlohmann::json saved;
  std::ifstream(dir + "/one.json") >> saved;
  ASSERT_EQ(saved["lights"].size(), 1u) << saved.dump();
  EXPECT_EQ(saved["lights"][0]["type"], "spot");
}

// The chosen light over the image: lesson 5's spot and its cone in the overlay's yellow
// (inspector/live/live_overlay.cpp: 1.0, 0.9, 0.3), which the scene itself does not show; b hides
// it.
int overlay_pixels(const std::string& path) {
  const Image im = read_image_codes(path);
  int n = 0;
  for (int j = 0; j < im.height(); ++j) {
    for (int i = 0; i < im.width(); ++i) {
      const Color c = im.at(i, j) * 255.0;
      if (std::lround(c.r) == 255 && std::abs(c.g - 229.5) <= 1 && std::abs(c.b - 76.5) <= 1) ++n;
    }
  }
  return n;
}

TEST(Live, TheChosenSpotsConeIsDrawnOverTheImageAndBHidesIt) {
  REQUIRE_DISPLAY();
  const std::string dir = folder();
  const auto r = live("lessons/05-shading/scene.json",
                      "--press l --screenshot " + shell_quote(dir + "/on.png") +
                          " --press b --screenshot " + shell_quote(dir + "/off.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(overlay_pixels(dir + "/on.png"), 500);
  EXPECT_EQ(overlay_pixels(dir + "/off.png"), 0);
}

TEST(Live, TheMenuOpensTheLessonsTheShowcaseAndTheRandomTriangles) {
  REQUIRE_DISPLAY();
  // The menu's last entry (M from the first) is the random triangles, doubled by *.
  const auto r = live("lessons/01-primary-rays/scene.json",
                      "--press m --print-panel --press M --press M --press asterisk --print-panel");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* entry :
       {"lesson 03-reflection", "lesson 07-hierarchies", "the showcase", "random triangles"})
    EXPECT_NE(r.output.find(entry), std::string::npos) << entry << "\n" << r.output;
  EXPECT_NE(r.output.find("lessons/02-local-frames/scene.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2000 random triangles"), std::string::npos) << r.output;
}

// Each lesson's README opens its scene live; the command, run headless (one --print-panel),
// must work as it stands.
TEST(Live, TheLessonsLiveCommandsRun) {
  REQUIRE_DISPLAY();
  int commands = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("lessons"))) {
    std::ifstream in(entry.path() / "README.md");
    const std::string program = "./build/bin/raystep-inspect --live ";
    for (std::string line; std::getline(in, line);) {
      if (line.rfind(program, 0) != 0) continue;
      ++commands;
      const auto r = run_command("cd " + shell_quote(source_path("")) + " && " +
                                 test::display_prefix() + test::inspect_program() + " --live " +
                                 line.substr(program.size()) + " --print-panel");
      EXPECT_EQ(r.exit_code, 0) << line << "\n" << r.output;
      EXPECT_NE(r.output.find("final 3"), std::string::npos) << line << "\n" << r.output;
    }
  }
  EXPECT_EQ(commands, 7);
}

TEST(Live, BadInputExitsTwoNamingTheFileAndASaveOverAnInputIsRefused) {
  REQUIRE_INSPECTOR();
  const std::string dir = folder();
  { std::ofstream(dir + "/broken.json") << "{\"version\": 1, \"camera\": "; }
  const auto bad = run_command(test::inspect_program() + " --live " +
                               shell_quote(dir + "/broken.json") + " --press Right");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("broken.json"), std::string::npos) << bad.output;

  const std::string scene = source_path("lessons/01-primary-rays/scene.json");
  const std::string before = test::read_all(scene);
  const auto over = run_command(test::inspect_program() + " --live " + shell_quote(scene) +
                                " --press Right --save-scene " + shell_quote(scene));
  EXPECT_EQ(over.exit_code, 2) << over.output;
  EXPECT_NE(over.output.find("--save-scene"), std::string::npos) << over.output;
  EXPECT_EQ(test::read_all(scene), before);

  const auto no_scene = run_command(test::inspect_program() + " --live " +
                                    shell_quote(dir + "/missing.json") + " --press Right");
  EXPECT_EQ(no_scene.exit_code, 2) << no_scene.output;
  EXPECT_NE(no_scene.output.find("missing.json"), std::string::npos) << no_scene.output;

  const auto both =
      run_command(test::inspect_program() + " tree.json --live " + shell_quote(scene));
  EXPECT_EQ(both.exit_code, 2) << both.output;
  const auto live_only = run_command(test::inspect_program() + " tree.json --save-image x.png");
  EXPECT_EQ(live_only.exit_code, 2) << live_only.output;
}

}  // namespace
}  // namespace raystep
