// Where raystep may write: never over one of the run's own inputs, never over
// anything but a regular file, a missing folder or a too-long name found before the render, no
// temporary file left behind by a signal, and a ray tree too large for memory is a clear error.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "support/paths.hpp"
#include "support/run.hpp"
#include "support/sanitizer.hpp"

extern char** environ;

namespace raystep {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

using test::read_all;

std::string raystep() { return test::shell_quote(test::bin_path("raystep")); }

// A scene with a mesh file and a texture beside it: the three inputs of a run.
struct SceneFolder {
  std::string dir, scene, mesh, texture;
};

SceneFolder make_scene_folder(const std::string& name) {
  SceneFolder f;
  f.dir = test::output_dir(name);
  f.scene = f.dir + "/scene.json";
  f.mesh = f.dir + "/tri.obj";
  f.texture = f.dir + "/checker.png";
  fs::copy_file(test::source_path("scenes/textures/checker.png"), f.texture);
  std::ofstream(f.mesh) << "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
  std::ofstream(f.scene) << R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "width": 16, "height": 12 },
    "lights": [ { "name": "l", "type": "omni", "position": [0, 0, 5], "intensity": [1, 1, 1] } ],
    "materials": [ { "name": "m", "color": [1, 1, 1], "texture": "checker.png" } ],
    "objects": [ { "name": "t", "mesh": { "file": "tri.obj" }, "material": "m" } ] })";
  return f;
}

// Everything in the folder other than the scene's own files: what a run left behind.
std::vector<std::string> left_behind(const SceneFolder& f) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(f.dir)) {
    const std::string p = e.path().string();
    if (p != f.scene && p != f.mesh && p != f.texture) out.push_back(e.path().filename().string());
  }
  return out;
}

std::string inputs_snapshot(const SceneFolder& f) {
  return read_all(f.scene) + read_all(f.mesh) + read_all(f.texture);
}

TEST(output_safety, refuses_to_write_over_an_input) {
  const SceneFolder f = make_scene_folder("output_safety_inputs");
  const std::string before = inputs_snapshot(f);
  const std::string s = test::shell_quote(f.scene);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"trace " + s + " --pixel 1,1 -o " + f.scene, "the scene file"},
      {"trace " + s + " --pixel 1,1 -o " + f.dir + "/./scene.json", "the scene file"},
      {"trace " + s + " --pixel 1,1 -o " + f.mesh, "a mesh"},
      {"render " + s + " -q -o " + f.texture, "a texture"},
      {"render " + s + " -q -o " + f.dir + "/out.png --save-scene " + f.scene, "the scene file"},
      {"render " + s + " -q -o " + f.dir + "/out.png --save-scene " + f.mesh, "a mesh"},
      {"render " + s + " -q -o " + f.dir + "/out.png --save-scene " + f.dir + "/out.png", "-o"},
  };
  for (const auto& [words, what] : cases) {
    SCOPED_TRACE(words);
    const auto r = test::run_command(raystep() + " " + words);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("error: command line: at "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
    EXPECT_EQ(inputs_snapshot(f), before);
    EXPECT_TRUE(left_behind(f).empty()) << left_behind(f).front();
  }
}

TEST(output_safety, an_input_reached_through_a_hard_link_or_symlinked_folder_is_refused) {
  const SceneFolder f = make_scene_folder("output_safety_links");
  const std::string before = inputs_snapshot(f);
  fs::create_hard_link(f.scene, f.dir + "/hard.json");
  fs::create_directory_symlink(f.dir, f.dir + "/again");
  for (const std::string& out : {f.dir + "/hard.json", f.dir + "/again/tri.obj"}) {
    SCOPED_TRACE(out);
    const auto r = test::run_command(raystep() + " trace " + f.scene + " --pixel 1,1 -o " + out);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("one of the run's inputs"), std::string::npos) << r.output;
  }
  EXPECT_EQ(inputs_snapshot(f), before);
}

// An object that takes its materials from its mesh file reads more files than the scene
// names: the OBJ's material library and the textures it names (scanned before any work,
// scene/mesh_named_files.hpp), and the textures of any other format (checked once the scene is
// built, before the render). -o and --save-scene onto one of them used to replace it.
TEST(output_safety, refuses_to_write_over_a_file_a_mesh_file_names) {
  const std::string dir = test::output_dir("output_safety_mesh_names");
  fs::copy_file(test::source_path("scenes/textures/checker.png"), dir + "/tex.png");
  std::ofstream(dir + "/m.mtl") << "newmtl red\nKd 1 0 0\nmap_Kd -s 1 1 1 tex.png\n";
  std::ofstream(dir + "/tri.obj") << "mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\n"
                                     "vt 1 0\nvt 0 1\nusemtl red\nf 1/1 2/2 3/3\n";
  // DirectX's text format: raystep does not scan it, so its texture is found after the build.
  std::ofstream(dir + "/tri.x")
      << "xof 0303txt 0032\nMesh tri {\n 3;\n -1.0;-1.0;0.0;,\n 1.0;-1.0;0.0;,\n 0.0;1.0;0.0;;\n"
         " 1;\n 3;0,1,2;;\n MeshTextureCoords {\n  3;\n  0.0;0.0;,\n  1.0;0.0;,\n  0.0;1.0;;\n }\n"
         " MeshMaterialList {\n  1;\n  1;\n  0;;\n  Material {\n   1.0;1.0;1.0;1.0;;\n   0.0;\n"
         "   0.0;0.0;0.0;;\n   0.0;0.0;0.0;;\n   TextureFilename {\n    \"tex.png\";\n   }\n  }\n"
         " }\n}\n";
  for (const std::string mesh : {"tri.obj", "tri.x"}) {
    std::ofstream(dir + "/" + mesh + ".json") << R"({ "format": "raystep-scene", "version": 1,
      "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "width": 8, "height": 8 },
      "materials": [], "objects": [ { "name": "t", "mesh": { "file": ")"
                                              << mesh << R"(" } } ] })";
  }
  const std::string png_before = read_all(dir + "/tex.png"), mtl_before = read_all(dir + "/m.mtl");
  const std::string obj = dir + "/tri.obj.json", x = dir + "/tri.x.json";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"render " + obj + " -q -o " + dir + "/tex.png", "names \"" + dir + "/tex.png\""},
      {"trace " + obj + " --pixel 1,1 -o " + dir + "/m.mtl", "names \"" + dir + "/m.mtl\""},
      {"render " + obj + " -q -o " + dir + "/a.png --save-scene " + dir + "/m.mtl", "m.mtl"},
      {"render " + obj + " -q -o " + dir + "/a.png --save-scene " + dir + "/tex.png", "tex.png"},
      {"render " + x + " -q -o " + dir + "/tex.png", "a texture the scene reads"},
      {"trace " + x + " --pixel 1,1 -o " + dir + "/tex.png", "a texture the scene reads"},
  };
  for (const auto& [words, what] : cases) {
    SCOPED_TRACE(words);
    const auto r = test::run_command(raystep() + " " + words);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("one of the run's inputs"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
    EXPECT_EQ(read_all(dir + "/tex.png"), png_before);
    EXPECT_EQ(read_all(dir + "/m.mtl"), mtl_before);
    EXPECT_FALSE(fs::exists(dir + "/a.png"));
  }
  // The same scene renders where nothing of its own is in the way.
  EXPECT_EQ(test::run_command(raystep() + " render " + obj + " -q -o " + dir + "/a.png").exit_code,
            0);
}

TEST(output_safety, refuses_anything_but_a_regular_file) {
  const SceneFolder f = make_scene_folder("output_safety_special");
  const std::string victim = f.dir + "/victim.json";
  std::ofstream(victim) << "precious";
  fs::create_symlink(victim, f.dir + "/link.json");
  fs::create_symlink(f.dir + "/nowhere.png", f.dir + "/dangling.png");
  ASSERT_EQ(::mkfifo((f.dir + "/fifo.json").c_str(), 0600), 0);
  fs::create_directory(f.dir + "/folder.png");
  std::vector<std::pair<std::string, std::string>> cases = {
      {"trace " + f.scene + " --pixel 1,1 -o " + f.dir + "/link.json", "a symbolic link"},
      {"render " + f.scene + " -q -o " + f.dir + "/dangling.png", "a symbolic link"},
      {"render " + f.scene + " -q -o " + f.dir + "/a.png --save-scene " + f.dir + "/link.json",
       "a symbolic link"},
      {"trace " + f.scene + " --pixel 1,1 -o " + f.dir + "/fifo.json", "a named pipe"},
      {"render " + f.scene + " -q -o " + f.dir + "/folder.png", "a folder"},
  };
  // A device node of our own, never /dev/null: as root, a raystep without this check would
  // replace the system's /dev/null by a regular file. Making one needs root; else it is skipped.
  const std::string device = f.dir + "/null-device";
  const bool have_device = ::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0;
  if (have_device) {
    cases.push_back({"trace " + f.scene + " --pixel 1,1 -o " + device, "a device"});
    cases.push_back(
        {"render " + f.scene + " -q -o " + f.dir + "/a.png --save-scene " + device, "a device"});
  }
  for (const auto& [words, what] : cases) {
    SCOPED_TRACE(words);
    const auto r = test::run_command(raystep() + " " + words);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
  }
  if (have_device) {
    EXPECT_TRUE(fs::is_character_file(device));
  }
  EXPECT_EQ(read_all(victim), "precious");
  EXPECT_TRUE(fs::is_symlink(f.dir + "/link.json"));
  EXPECT_TRUE(fs::is_symlink(f.dir + "/dangling.png"));
  EXPECT_TRUE(fs::is_fifo(f.dir + "/fifo.json"));
  EXPECT_FALSE(fs::exists(f.dir + "/a.png"));
}

TEST(output_safety, a_missing_folder_or_too_long_name_is_found_before_the_render) {
  const SceneFolder f = make_scene_folder("output_safety_folder");
  // Rendering or tracing the whole showcase like this takes tens of seconds: failing as fast
  // as a plain option error shows that the check came first.
  const std::string showcase = test::source_path("scenes/showcase.json");
  const std::string render = "render " + showcase + " --accel brute --aa -q -o ";
  const std::string trace = "trace " + showcase + " --region 0,0,799,599 -o ";
  const std::string long_name(250, 'n');  // fits NAME_MAX (255), but not with ".partial-XXXXXX"
  std::ofstream(f.dir + "/plain-file") << "x";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {render + f.dir + "/no/such/folder/a.png", "no such folder"},
      {render + f.dir + "/plain-file/a.png", "not a folder"},
      {render + f.dir + "/a.png --save-scene " + f.dir + "/none/s.json", "no such folder"},
      {trace + f.dir + "/none/t.json", "no such folder"},
      {render + f.dir + "/" + long_name + ".png", "characters"},
      {trace + f.dir + "/" + long_name + ".json", "characters"},
  };
  auto seconds_of = [](const std::string& words, test::RunResult* result) {
    const auto start = Clock::now();
    *result = test::run_command(raystep() + " " + words);
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  test::RunResult baseline;
  const double option_error = seconds_of(render + f.dir + "/a.png --depth 65", &baseline);
  ASSERT_EQ(baseline.exit_code, 2) << baseline.output;
  for (const auto& [words, what] : cases) {
    SCOPED_TRACE(words);
    test::RunResult r;
    const double seconds = seconds_of(words, &r);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
    EXPECT_LT(seconds, option_error + 2.0) << "the check must come before the render";
    EXPECT_EQ(left_behind(f).size(), 1u) << "only plain-file";
  }
}

TEST(output_safety, an_existing_regular_file_is_replaced_as_before) {
  const SceneFolder f = make_scene_folder("output_safety_replace");
  std::ofstream(f.dir + "/t.json") << "old";
  const auto r =
      test::run_command(raystep() + " trace " + f.scene + " --pixel 1,1 -o " + f.dir + "/t.json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_all(f.dir + "/t.json"), "old");
  EXPECT_EQ(left_behind(f).size(), 1u);
}

// A signal during a render: the process stops with that signal's code and leaves no file.
// Whether the folder holds a temporary file yet (the trace has started writing).
bool has_partial_file(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".partial-") != std::string::npos) return true;
  }
  return false;
}

// Starts the command, waits until `ready` (at most 30 s), sends the signal, returns the exit code.
int run_and_signal(std::vector<std::string> args, int signal_number,
                   const std::function<bool()>& ready) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  const auto give_up = Clock::now() + std::chrono::seconds(30);
  while (!ready() && Clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(pid, signal_number);
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int render_and_signal(const std::string& out, int signal_number) {
  return run_and_signal(
      {test::bin_path("raystep"), "render", test::source_path("scenes/showcase.json"), "--accel",
       "brute", "--width", "400", "--height", "300", "-q", "-o", out},
      signal_number, [start = Clock::now()] {  // well into the render
        return Clock::now() - start > std::chrono::milliseconds(1500);
      });
}

// A trace streams its pixels to the temporary file from the start.
int trace_and_signal(const std::string& out, int signal_number) {
  return run_and_signal(
      {test::bin_path("raystep"), "trace", test::source_path("scenes/showcase.json"), "--region",
       "0,0,799,599", "-o", out},
      signal_number,
      [dir = fs::path(out).parent_path().string()] { return has_partial_file(dir); });
}

TEST(output_safety, termination_signals_leave_nothing) {
  for (const int s : {SIGTERM, SIGHUP, SIGINT, SIGUSR1, SIGALRM}) {
    SCOPED_TRACE(strsignal(s));
    const std::string dir = test::output_dir("output_safety_signal");
    EXPECT_EQ(render_and_signal(dir + "/slow.png", s), s == SIGINT ? 130 : 128 + s);
    EXPECT_TRUE(fs::is_empty(dir)) << fs::directory_iterator(dir)->path();
    EXPECT_EQ(trace_and_signal(dir + "/slow.json", s), s == SIGINT ? 130 : 128 + s);
    EXPECT_TRUE(fs::is_empty(dir)) << fs::directory_iterator(dir)->path();
  }
}

// A file-size limit (ulimit -f) stops the write itself: the partial file must still go.
TEST(output_safety, file_size_limit_leaves_nothing) {
  const SceneFolder f = make_scene_folder("output_safety_xfsz");
  const auto r = test::run_command("ulimit -f 8; " + raystep() + " trace " + f.scene +
                                   " --region 0,0,15,11 -o " + f.dir + "/t.json");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(left_behind(f).empty()) << left_behind(f).front();
}

// After SIGKILL nothing can clean up at once; the next run writing the same output removes the
// temporary files no live process holds.
TEST(output_safety, a_later_run_removes_partial_files_of_a_killed_one) {
  const std::string dir = test::output_dir("output_safety_killed");
  EXPECT_EQ(trace_and_signal(dir + "/slow.json", SIGKILL), 128 + SIGKILL);
  std::vector<fs::path> partial;
  for (const auto& e : fs::directory_iterator(dir)) partial.push_back(e.path());
  ASSERT_EQ(partial.size(), 1u) << "the killed run's temporary file";
  EXPECT_NE(partial[0].filename().string().find(".slow.partial-"), std::string::npos);
  // Old enough to be sure its creator is not between creating and locking it.
  fs::last_write_time(partial[0], fs::file_time_type::clock::now() - std::chrono::minutes(5));
  const auto r = test::run_command(raystep() + " trace " +
                                   test::source_path("lessons/01-primary-rays/scene.json") +
                                   " --pixel 1,1 -o " + dir + "/slow.json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(partial[0]));
  EXPECT_TRUE(fs::exists(dir + "/slow.json"));
}

// JSON holds only UTF-8; a path with other bytes (a Latin-1 folder name) must not end in a raw
// nlohmann type_error. The ray tree's header replaces such bytes (it only records the path); a
// saved scene cannot, since its paths must still find the files, so that is a clear error.
TEST(output_safety, a_path_that_is_not_utf8_is_no_json_error) {
  const std::string dir = test::output_dir("output_safety_utf8");
  const std::string odd = dir + "/caf\xe9";  // Latin-1 e-acute: not UTF-8
  fs::create_directory(odd);
  fs::copy_file(test::source_path("scenes/textures/checker.png"), odd + "/checker.png");
  std::ofstream(odd + "/scene.json") << R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "width": 16, "height": 12 },
    "materials": [ { "name": "m", "color": [1, 1, 1], "texture": "checker.png" } ],
    "objects": [ { "name": "b", "shape": { "type": "box", "min": [-1, -1, -1], "max": [1, 1, 1] }, "material": "m" } ] })";
  const std::string scene = test::shell_quote(odd + "/scene.json");
  const auto traced =
      test::run_command(raystep() + " trace " + scene + " --pixel 1,1 -o " + dir + "/t.json");
  EXPECT_EQ(traced.exit_code, 0) << traced.output;
  EXPECT_EQ(traced.output.find("type_error"), std::string::npos) << traced.output;
  EXPECT_TRUE(fs::exists(dir + "/t.json"));
  // Saved beside it, the texture's path stays "checker.png": nothing to refuse.
  const auto beside =
      test::run_command(raystep() + " render " + scene + " -q -o " + dir + "/a.png --save-scene " +
                        test::shell_quote(odd + "/saved.json"));
  EXPECT_EQ(beside.exit_code, 0) << beside.output;
  // Saved one folder up, it would have to be "caf\xe9/checker.png".
  const auto above = test::run_command(raystep() + " render " + scene + " -q -o " + dir +
                                       "/b.png --save-scene " + dir + "/saved.json");
  EXPECT_EQ(above.exit_code, 2) << above.output;
  EXPECT_EQ(above.output.find("type_error"), std::string::npos) << above.output;
  EXPECT_NE(above.output.find("/materials/0/texture"), std::string::npos) << above.output;
  EXPECT_NE(above.output.find("UTF-8"), std::string::npos) << above.output;
  EXPECT_FALSE(fs::exists(dir + "/saved.json"));
}

// A ray tree too large for memory (glass between mirrors doubles the rays each generation, and
// --min-weight 0 lets every one of them be traced) is bad input -- lower --depth -- not a
// crash, and it leaves no partial file.
TEST(output_safety, a_ray_tree_too_large_for_memory_is_a_clear_error) {
  if (test::kAddressSanitizer)
    GTEST_SKIP() << "ulimit -v leaves no room for AddressSanitizer's shadow memory";
  const std::string dir = test::output_dir("output_safety_memory");
  std::ofstream(dir + "/hall.json") << R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 0], "look_at": [0.3, 0.2, -1], "width": 64, "height": 48 },
    "lights": [ { "name": "l", "type": "omni", "position": [0.5, 0.5, 0.5], "intensity": [1, 1, 1] } ],
    "materials": [
      { "name": "mirror", "color": [1, 1, 1], "ka": 0.1, "kd": 0.1, "kr": 0.8 },
      { "name": "glass", "color": [1, 1, 1], "ka": 0.1, "kd": 0.1, "kr": 0.4, "kt": 0.5 } ],
    "objects": [
      { "name": "outer", "shape": { "type": "box", "min": [-3, -3, -3], "max": [3, 3, 3] }, "material": "mirror" },
      { "name": "inner", "shape": { "type": "box", "min": [-2, -2, -2], "max": [2, 2, 2] }, "material": "glass",
        "refraction_index": 1.0 } ] })";
  const auto r = test::run_command("ulimit -v 1500000; " + raystep() + " trace " + dir +
                                   "/hall.json --stage refraction --transparency simple --depth 64 "
                                   "--min-weight 0 --pixel 10,10 -o " +
                                   dir + "/t.json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: " + dir + "/t.json: expected a ray tree that fits in memory"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--depth"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate"), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "hall.json");
}

// Out of memory anywhere else in a run (here the 8 million triangles of a plane, within every
// limit of the scene file, in 600 MB of address space) is bad input too: exit code 2, a message
// naming the scene and the limit, no std::terminate and no output.
TEST(output_safety, out_of_memory_names_the_scene_and_the_limit) {
  if (test::kAddressSanitizer)
    GTEST_SKIP() << "ulimit -v leaves no room for AddressSanitizer's shadow memory";
  const std::string dir = test::output_dir("output_safety_memory_scene");
  std::ofstream(dir + "/plane.json") << R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "width": 8, "height": 8 },
    "materials": [ { "name": "m" } ],
    "objects": [ { "name": "p", "material": "m",
                   "shape": { "type": "plane", "size": 10, "divisions": 2000 } } ] })";
  for (const std::string command :
       {"render " + dir + "/plane.json -q -o " + dir + "/p.png",
        "trace " + dir + "/plane.json --pixel 1,1 -o " + dir + "/p.json"}) {
    SCOPED_TRACE(command);
    const auto r = test::run_command("ulimit -v 600000; " + raystep() + " " + command);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("error: " + dir +
                            "/plane.json: expected a run that fits in the 0.57 "
                            "GiB limit of ulimit -v"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("terminate"), std::string::npos) << r.output;
    for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "plane.json");
  }
}

// The other programs' outputs are asked the same question: raystep-student compare-images'
// pictures, raystep-inspect's screenshot and its exported .vtp files.
TEST(output_safety, the_student_and_inspector_outputs_are_checked_too) {
  const SceneFolder f = make_scene_folder("output_safety_other_programs");
  const std::string png = f.dir + "/a.png", other = f.dir + "/b.png", tree = f.dir + "/t.json";
  ASSERT_EQ(test::run_command(raystep() + " render " + f.scene + " -q -o " + png).exit_code, 0);
  fs::copy_file(png, other);
  ASSERT_EQ(
      test::run_command(raystep() + " trace " + f.scene + " --pixel 3,3 -o " + tree).exit_code, 0);
  const std::string png_before = read_all(png), tree_before = read_all(tree);
  const std::string student = test::shell_quote(test::bin_path("raystep-student"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {student + " compare-images " + png + " " + other + " --diff " + png, "at --diff"},
      {student + " compare-images " + png + " " + other + " --yours-png " + f.dir +
           "/c.png --engine-png " + f.dir + "/c.png",
       "at --engine-png"},
      {student + " compare-images " + png + " " + other + " --tolerance nan", "--tolerance"},
  };
  std::vector<std::pair<std::string, std::string>> all = cases;
  if (fs::exists(test::bin_path("raystep-inspect"))) {
    const std::string inspect = test::shell_quote(test::bin_path("raystep-inspect"));
    all.push_back({inspect + " " + tree + " --screenshot " + tree, "at --screenshot"});
    fs::create_directories(f.dir + "/vtp");
    fs::create_symlink(png, f.dir + "/vtp/hits.vtp");
    all.push_back({inspect + " " + tree + " --export-vtp " + f.dir + "/vtp", "a symbolic link"});
  }
  for (const auto& [command, words] : all) {
    const auto r = test::run_command(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << command << "\n" << r.output;
  }
  EXPECT_EQ(read_all(png), png_before);
  EXPECT_EQ(read_all(tree), tree_before);
  EXPECT_FALSE(fs::exists(f.dir + "/c.png"));
  EXPECT_FALSE(fs::exists(f.dir + "/vtp/rays.vtp"))
      << "nothing is exported when one name is refused";
}

}  // namespace
}  // namespace raystep
