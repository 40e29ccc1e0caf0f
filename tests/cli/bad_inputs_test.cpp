// Bad input never crashes (issue: reliability). Each broken scene in tests/bad-inputs/ must get
// exit code 2 and a message naming the file and the place, and leave no output file.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "support/paths.hpp"
#include "support/run.hpp"
#include "support/sanitizer.hpp"

extern char** environ;

namespace raystep {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string file, place, note;
};

std::vector<BadInput> corpus() {
  std::ifstream in(test::source_path("tests/bad-inputs/expected.tsv"));
  std::vector<BadInput> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto t1 = line.find('\t'), t2 = line.find('\t', t1 + 1);
    out.push_back({line.substr(0, t1), line.substr(t1 + 1, t2 - t1 - 1), line.substr(t2 + 1)});
  }
  return out;
}

bool folder_is_empty(const std::string& dir) { return fs::is_empty(dir); }

TEST(bad_inputs, corpus_has_at_least_forty_cases) { EXPECT_GE(corpus().size(), 40u); }

TEST(bad_inputs, every_case_is_a_clear_error_with_no_output) {
  const std::string dir = test::output_dir("bad_inputs");
  const std::string raystep = test::bin_path("raystep");
  for (const auto& c : corpus()) {
    SCOPED_TRACE(c.file + " (" + c.note + ")");
    const std::string scene = "cd '" + test::source_path("tests/bad-inputs") + "' && " + raystep;
    for (const std::string& command :
         {scene + " render " + c.file + " -o " + dir + "/image.png",
          scene + " trace " + c.file + " --pixel 1,1 -o " + dir + "/tree.json"}) {
      const auto r = test::run_command(command);
      EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
      EXPECT_NE(r.output.find("error: " + c.file), std::string::npos) << r.output;
      EXPECT_NE(r.output.find(c.place), std::string::npos)
          << "place " << c.place << ": " << r.output;
      EXPECT_NE(r.output.find("expected"), std::string::npos) << r.output;
      EXPECT_EQ(r.output.find("Sanitizer"), std::string::npos) << r.output;
      EXPECT_TRUE(folder_is_empty(dir)) << "output left behind by: " << command;
      fs::remove_all(dir);
      fs::create_directories(dir);
    }
  }
}

TEST(bad_inputs, command_line_errors) {
  const std::string dir = test::output_dir("bad_arguments");
  const std::string raystep = test::bin_path("raystep");
  const std::string scene = test::source_path("lessons/01-primary-rays/scene.json");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {raystep + " render " + scene + " --depth 65 -o " + dir + "/a.png", "--depth"},
      {raystep + " render " + scene + " --width 0 -o " + dir + "/a.png", "--width"},
      {raystep + " render " + scene + " --stage bouncing -o " + dir + "/a.png", "--stage"},
      {raystep + " render " + test::source_path("lessons") + " -o " + dir + "/a.png",
       "a directory"},
      {raystep + " render " + dir + "/none.json -o " + dir + "/a.png", "no such file"},
      {raystep + " render " + scene + " -o " + dir + "/a.unknown", "-o"},
      {raystep + " render " + scene + " --object teapot --rotate-y 10 -o " + dir + "/a.png",
       "--object"},
      {raystep + " trace " + scene + " --pixel '3;4' -o " + dir + "/t.json", "--pixel"},
      {raystep + " trace " + scene + " --region 0,0,999,1 -o " + dir + "/t.json", "--region"},
      {raystep + " trace " + scene + " -o " + dir + "/t.json", "at least one pixel"},
  };
  for (const auto& [command, words] : cases) {
    const auto r = test::run_command(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << command << "\n" << r.output;
    EXPECT_TRUE(folder_is_empty(dir)) << command;
  }
}

TEST(bad_inputs, warnings_name_unknown_fields_and_count_degenerate_triangles) {
  const std::string dir = test::output_dir("warnings");
  std::ofstream(dir + "/scene.json") << R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "width": 16, "height": 12, "fov": 40 },
    "materials": [ { "name": "m", "colour": [1, 0, 0] } ],
    "objects": [ { "material": "m", "mesh": {
      "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]],
      "triangles": [[0, 1, 2], [0, 1, 3]] } } ] })";
  const auto r = test::run_command(test::bin_path("raystep") + " render " + dir +
                                   "/scene.json -q -o " + dir + "/a.png");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("/camera/fov: unknown field \"fov\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/materials/0/colour: unknown field"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dropped 1 degenerate (zero-area) triangle"), std::string::npos)
      << r.output;
}

// Ctrl-C during a render: exit code 130, and no file, partial or final.
TEST(bad_inputs, interrupted_render_leaves_nothing) {
  const std::string dir = test::output_dir("interrupted");
  const std::string out = dir + "/slow.png";
  std::vector<std::string> args = {test::bin_path("raystep"),
                                   "render",
                                   test::source_path("scenes/showcase.json"),
                                   "--accel",
                                   "brute",
                                   "--width",
                                   "400",
                                   "--height",
                                   "300",
                                   "-q",
                                   "-o",
                                   out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // well into the render
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(folder_is_empty(dir));
}

// Ctrl-C while a large mesh is being imported (in the sandbox's child): the same exit code 130
// at once, not the import's timeout a minute later.
TEST(bad_inputs, interrupted_mesh_import_stops_at_once) {
  const std::string dir = test::output_dir("interrupted_import");
  {
    // A grid of 2 million triangles, about 50 MB: some seconds of importing. An OFF file, so
    // that assimp reads it, in the sandbox (an OBJ or PLY of this size is read in under one).
    std::ofstream off(dir + "/grid.off");
    constexpr int n = 1000;
    off << "OFF\n" << (n + 1) * (n + 1) << " " << 2 * n * n << " 0\n";
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) off << i << " " << j << " 0\n";
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        off << "3 " << a << " " << b << " " << d << "\n3 " << a << " " << d << " " << c << "\n";
      }
    }
  }
  std::ofstream(dir + "/scene.json") << R"({"format": "raystep-scene", "version": 1,
    "camera": { "position": [500, 500, 900], "look_at": [500, 500, 0], "width": 16, "height": 12 },
    "materials": [ { "name": "m" } ], "objects": [ { "material": "m", "mesh": { "file": "grid.off" } } ] })";
  std::vector<std::string> args = {
      test::bin_path("raystep"), "render", dir + "/scene.json", "-q", "-o", dir + "/out.png"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // startup, then into the import
  const auto pressed = std::chrono::steady_clock::now();
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - pressed).count();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_LT(seconds, 3.0) << "Ctrl-C waited for the import";
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.png"));
}

// Ctrl-C while a large scene file is read (its text checked, parsed, its inline mesh read and
// built): exit code 130 within a second or so, not when the whole file has been read.
TEST(bad_inputs, interrupted_scene_load_stops_at_once) {
  const std::string dir = test::output_dir("interrupted_load");
  {
    // A grid of 4 million inline triangles, about 110 MB: seconds of loading.
    std::ofstream scene(dir + "/scene.json");
    constexpr int n = 1400;
    scene << R"({"format": "raystep-scene", "version": 1,
      "camera": { "position": [700, 700, 1400], "look_at": [700, 700, 0], "width": 16, "height": 12 },
      "materials": [ { "name": "m" } ],
      "objects": [ { "material": "m", "mesh": { "vertices": [)";
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) scene << (i || j ? ",[" : "[") << i << "," << j << ",0]";
    scene << "], \"triangles\": [";
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        scene << (i || j ? ",[" : "[") << a << "," << b << "," << d << "],[" << a << "," << d << ","
              << c << "]";
      }
    }
    scene << "] } } ] }";
  }
  for (const int delay_ms : {300, 1500, 3000}) {  // in the text check, the parse, the mesh
    SCOPED_TRACE("Ctrl-C after " + std::to_string(delay_ms) + " ms");
    std::vector<std::string> args = {
        test::bin_path("raystep"), "render", dir + "/scene.json", "--accel", "brute", "-q", "-o",
        dir + "/out.png"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    const auto pressed = std::chrono::steady_clock::now();
    ::kill(pid, SIGINT);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - pressed).count();
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    // AddressSanitizer makes the unwinding some three times slower.
    EXPECT_LT(seconds, test::kAddressSanitizer ? 6.0 : 2.5)
        << "Ctrl-C waited for the scene to load";
    EXPECT_FALSE(std::filesystem::exists(dir + "/out.png"));
  }
}

}  // namespace
}  // namespace raystep
