// The command line as people expect it: --version, CLI11's errors in raystep's own
// "error: ..." style with a did-you-mean, and warnings about materials the chosen transparency
// model ignores, printed once by `render` and by `trace`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "cli/command_line_errors.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

using test::shell_quote;

size_t count(const std::string& text, const std::string& piece) {
  size_t n = 0;
  for (size_t at = text.find(piece); at != std::string::npos; at = text.find(piece, at + 1)) ++n;
  return n;
}

TEST(command_line_habits, version_names_raystep_and_its_libraries) {
  std::vector<std::string> programs = {"raystep", "raystep-student"};
  if (std::filesystem::exists(test::bin_path("raystep-inspect"))) {
    programs.push_back("raystep-inspect");  // without a display: --version opens no window
  }
  for (const std::string& program : programs) {
    const auto r = test::run_command(shell_quote(test::bin_path(program)) + " --version");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(
        std::regex_search(r.output, std::regex("^" + program + " [0-9]+\\.[0-9]+\\.[0-9]+\n")))
        << r.output;
    std::vector<std::string> libraries = {"OpenImageIO",   "assimp", "TBB",
                                          "nlohmann-json", "GLM",    "CLI11"};
    if (program == "raystep-inspect") libraries.push_back("VTK");
    for (const std::string& library : libraries) {
      EXPECT_TRUE(std::regex_search(
          r.output, std::regex(std::string("\n  ") + library + " +[0-9]+\\.[0-9]+")))
          << library << " in\n"
          << r.output;
    }
  }
}

// Each mistake, the words its message must hold, and none of CLI11's own wording.
TEST(command_line_habits, parse_errors_read_like_the_others_and_suggest_what_was_meant) {
  const std::string dir = test::output_dir("command_line_habits_errors");
  const std::string raystep = shell_quote(test::bin_path("raystep"));
  const std::string scene = shell_quote(test::source_path("lessons/01-primary-rays/scene.json"));
  const std::string render = raystep + " render " + scene + " -o " + dir + "/a.png ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {render + "--dpth 3", "error: command line: at --dpth: expected an option of raystep render"},
      {render + "--dpth 3", "did you mean --depth?"},
      {render + "--dpth=3", "did you mean --depth?"},
      {render + "--transp simple", "did you mean --transparency?"},
      {render + "--stage shadws",
       "error: command line: at --stage: expected one of primary, frames, reflection, "
       "refraction, shading, shadows, hierarchies, found \"shadws\"; did you mean shadows?"},
      {render + "--transparency refractoin", "did you mean refraction?"},
      {render + "--accel bhv", "did you mean bvh?"},
      {render + "--texture-filter mipmaps", "did you mean mipmap?"},
      {render + "--sphere-order nearest", "did you mean nearest-first?"},
      {render + "--stage bouncing", "found \"bouncing\""},
      {render + "--depth 65",
       "error: command line: at --depth: expected a number from 1 to 64, found 65"},
      {render + "--depth", "error: command line: at --depth: expected a value"},
      {raystep + " render " + scene, "error: command line: at --output: expected a value"},
      {raystep + " render -o " + dir + "/a.png",
       "error: command line: at scene: expected a scene file"},
      {raystep + " rendr " + scene,
       "error: command line: at rendr: expected a command (render, trace"},
      {raystep + " rendr " + scene, "did you mean render?"},
      {raystep, "error: command line: expected a command"},
      {raystep + " trace " + scene + " --region 1,2 -o " + dir + "/t.json",
       "error: command line: at --region: expected 4 values, found 2"},
  };
  for (const auto& [command, words] : cases) {
    const auto r = test::run_command(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << command << "\n" << r.output;
    EXPECT_EQ(r.output.find("Run with --help"), std::string::npos) << r.output;
    EXPECT_EQ(count(r.output, "error: "), 1u) << r.output;
  }
  // A typo far from every option gets no guess.
  const auto far = test::run_command(render + "--frobnicate");
  EXPECT_NE(far.output.find("at --frobnicate: expected an option"), std::string::npos)
      << far.output;
  EXPECT_EQ(far.output.find("did you mean"), std::string::npos) << far.output;
}

// raystep-inspect's options are parsed the same way (no display is needed to refuse them).
TEST(command_line_habits, the_inspector_reads_its_mistakes_the_same_way) {
  if (!std::filesystem::exists(test::bin_path("raystep-inspect"))) GTEST_SKIP() << "not built";
  const std::string inspect = shell_quote(test::bin_path("raystep-inspect"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {inspect,
       "error: command line: at TREE.json: expected a ray-tree file (or --live SCENE), found none"},
      {inspect + " t.json --veiw top", "at --veiw: expected an option of raystep-inspect"},
      {inspect + " t.json --veiw top", "did you mean --view?"},
      {inspect + " t.json --view tpo",
       "at --view: expected one of camera, top, side, fit, found \"tpo\"; did you mean top?"},
      {inspect + " t.json --spheres al", "did you mean all?"},
      {inspect + " t.json --kind shadows", "did you mean shadow?"},
  };
  for (const auto& [command, words] : cases) {
    const auto r = test::run_command(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << command << "\n" << r.output;
    EXPECT_EQ(r.output.find("Run with --help"), std::string::npos) << r.output;
  }
}

TEST(command_line_habits, one_of_accepts_its_names_and_suggests_the_nearest) {
  const CLI::Validator v = cli::one_of({"nearest", "mipmap"});
  std::string good = "mipmap", typo = "mimpap", far = "bilinear";
  EXPECT_EQ(v(good), "");
  EXPECT_EQ(v(typo), "expected one of nearest, mipmap, found \"mimpap\"; did you mean mipmap?");
  EXPECT_EQ(v(far), "expected one of nearest, mipmap, found \"bilinear\"");
}

// The issue's mirror: kr 0.8 under the default refraction model renders as clear glass.
TEST(command_line_habits, render_and_trace_warn_once_about_a_material_the_model_ignores) {
  const std::string dir = test::output_dir("command_line_habits_mirror");
  std::ofstream(dir + "/mirror.json") << R"({ "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "width": 16, "height": 12 },
    "lights": [ { "type": "omni", "position": [3, 3, 3] } ],
    "materials": [ { "name": "wall" },
                   { "name": "mirror", "ka": 0, "kd": 0.1, "ks": 0.1, "kr": 0.8 } ],
    "objects": [ { "name": "a", "material": "mirror", "shape": { "type": "sphere" } },
                 { "name": "b", "material": "mirror",
                   "shape": { "type": "sphere", "center": [2, 0, 0] } },
                 { "material": "wall", "shape": { "type": "plane", "center": [0, -1, 0] } } ] })";
  const std::string raystep = shell_quote(test::bin_path("raystep"));
  const std::string scene = shell_quote(dir + "/mirror.json");
  const std::string warning =
      "warning: " + dir + "/mirror.json: at /materials/1 (\"mirror\"): kr 0.8";
  for (const std::string& command :
       {raystep + " render " + scene + " -q -o " + dir + "/a.png",
        raystep + " trace " + scene + " --pixel 8,6 -o " + dir + "/t.json"}) {
    const auto r = test::run_command(command);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(count(r.output, warning), 1u) << command << "\n" << r.output;
    EXPECT_EQ(count(r.output, "warning: "), 1u) << r.output;
  }
  // The simple model reads kr: nothing to warn about; nor at stage reflection.
  for (const std::string& options : {"--transparency simple", "--stage reflection"}) {
    const auto r =
        test::run_command(raystep + " render " + scene + " -q -o " + dir + "/b.png " + options);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("warning: "), std::string::npos) << options << "\n" << r.output;
  }
}

}  // namespace
}  // namespace raystep
