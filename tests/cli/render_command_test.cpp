// `raystep render` end to end: the binary a student runs. It must write the image it was asked
// for (size and content checked by reading it back), refuse bad input with exit code 2 and a
// message naming the file and the place, and never leave a partial file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;
using test::bin_path;
using test::output_dir;
using test::run_command;
using test::source_path;

std::string quoted(const std::string& s) { return test::shell_quote(s); }

std::string raystep() { return quoted(bin_path("raystep")); }

std::string lesson_scene() { return source_path("lessons/01-primary-rays/scene.json"); }

// Every entry in a folder, hidden ones (".name.partial") included.
std::vector<std::string> entries(const std::string& folder) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(folder)) out.push_back(e.path().filename().string());
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += n + " ";
  return s;
}

TEST(RenderCommand, RendersTheLessonSceneToPng) {
  const std::string out = output_dir("RenderCommand.RendersTheLessonSceneToPng") + "/lesson1.png";
  const auto r = run_command(raystep() + " render " + quoted(lesson_scene()) + " -o " +
                             quoted(out) + " --width 64 --height 48 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out)) << r.output;

  const Image image = read_image(out);
  ASSERT_EQ(image.width(), 64);
  ASSERT_EQ(image.height(), 48);

  // Not a blank image: some pixel differs from the first.
  bool varied = false;
  for (int y = 0; y < image.height() && !varied; ++y)
    for (int x = 0; x < image.width() && !varied; ++x) varied = image.at(x, y) != image.at(0, 0);
  EXPECT_TRUE(varied) << "every pixel has the same colour";

  // The camera looks slightly down at objects no higher than itself: the top rows see only the
  // sky, the scene's background [0.55, 0.7, 0.9], stored in 8 bits (so within 1/255).
  const Color background{0.55, 0.7, 0.9};
  const double tol = 1.0 / 255.0 + 1e-6;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Color c = image.at(x, y);
      ASSERT_NEAR(c.r, background.r, tol) << "pixel " << x << ", " << y;
      ASSERT_NEAR(c.g, background.g, tol) << "pixel " << x << ", " << y;
      ASSERT_NEAR(c.b, background.b, tol) << "pixel " << x << ", " << y;
    }
  }
  // The bottom centre sees the floor, not the sky.
  const Color floor = image.at(image.width() / 2, image.height() - 2);
  EXPECT_GT(glm::length(floor - background), 0.05)
      << "bottom centre is the background: " << floor.r << ", " << floor.g << ", " << floor.b;
}

TEST(RenderCommand, BadSceneExitsWith2AndLeavesNoFile) {
  const std::string in = output_dir("RenderCommand.BadScene.in") + "/broken.json";
  std::ofstream(in) << R"({ "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "width": -3 },
    "materials": [], "objects": [] })";
  const std::string folder = output_dir("RenderCommand.BadScene.out");
  const auto r =
      run_command(raystep() + " render " + quoted(in) + " -o " + quoted(folder + "/x.png") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  // "error: FILE: at /json/pointer: expected ..., found ..."
  EXPECT_NE(r.output.find("error: " + in + ": at /camera/width: expected "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("found number -3"), std::string::npos) << r.output;
  EXPECT_TRUE(entries(folder).empty()) << "left behind: " << joined(entries(folder));
}

TEST(RenderCommand, MissingMeshExitsWith2AndLeavesNoFile) {
  // This one fails later, while the scene is built, after the file parsed.
  const std::string in = output_dir("RenderCommand.MissingMesh.in") + "/scene.json";
  std::ofstream(in) << R"({ "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "materials": [ { "name": "m" } ],
    "objects": [ { "mesh": { "file": "gone.obj" }, "material": "m" } ] })";
  const std::string folder = output_dir("RenderCommand.MissingMesh.out");
  const auto r =
      run_command(raystep() + " render " + quoted(in) + " -o " + quoted(folder + "/x.png") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(in + ": at /objects/0/mesh/file"), std::string::npos) << r.output;
  EXPECT_TRUE(entries(folder).empty()) << "left behind: " << joined(entries(folder));
}

TEST(RenderCommand, MissingSceneFileExitsWith2) {
  const std::string folder = output_dir("RenderCommand.MissingScene");
  const auto r = run_command(raystep() + " render " + quoted(folder + "/none.json") + " -o " +
                             quoted(folder + "/x.png") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(folder + "/none.json"), std::string::npos) << r.output;
  EXPECT_TRUE(entries(folder).empty()) << "left behind: " << joined(entries(folder));
}

TEST(RenderCommand, UnknownOutputExtensionExitsWith2) {
  const std::string folder = output_dir("RenderCommand.UnknownExtension");
  const auto r = run_command(raystep() + " render " + quoted(lesson_scene()) + " -o " +
                             quoted(folder + "/image.notaformat") + " --width 8 --height 6 -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("image.notaformat"), std::string::npos) << r.output;
  EXPECT_TRUE(entries(folder).empty()) << "left behind: " << joined(entries(folder));
}

TEST(RenderCommand, BadOptionValueExitsWith2) {
  const std::string folder = output_dir("RenderCommand.BadOption");
  const auto r = run_command(raystep() + " render " + quoted(lesson_scene()) + " -o " +
                             quoted(folder + "/x.png") + " --stage nonsense -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--stage"), std::string::npos) << r.output;
  EXPECT_TRUE(entries(folder).empty()) << "left behind: " << joined(entries(folder));
}

TEST(RenderCommand, HelpListsTheOptions) {
  const auto r = run_command(raystep() + " render --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* option :
       {"--stage", "--aa", "--threads", "--depth", "--width", "--height", "--accel", "--output"}) {
    EXPECT_NE(r.output.find(option), std::string::npos) << option << " missing from:\n" << r.output;
  }
  // The top-level help names the command.
  const auto top = run_command(raystep() + " --help");
  EXPECT_EQ(top.exit_code, 0) << top.output;
  EXPECT_NE(top.output.find("render"), std::string::npos) << top.output;
}

}  // namespace
}  // namespace raystep
