#include "live/tree_windows.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "render/tracer.hpp"
#include "scene/scene_json.hpp"
#include "trace/pixel_trace.hpp"
#include "trace/ray_tree_json.hpp"
#include "trace/scene_reference.hpp"

extern char** environ;

namespace raystep::inspect {

namespace fs = std::filesystem;

namespace {

// This program, to run again as the inspector.
std::string self() {
  std::error_code e;
  const fs::path p = fs::read_symlink("/proc/self/exe", e);
  return e ? std::string("raystep-inspect") : p.string();
}

int spawn(const std::vector<std::string>& words) {
  std::vector<char*> argv;
  for (const auto& w : words) argv.push_back(const_cast<char*>(w.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  std::cout.flush();
  std::cerr.flush();
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("could not start " + words[0]);
  return pid;
}

}  // namespace

TreeWindows::~TreeWindows() {
  close_all();
  if (!folder_.empty()) {
    std::error_code e;
    fs::remove_all(folder_, e);
  }
}

std::string TreeWindows::folder() {
  if (folder_.empty()) {
    std::string pattern = (fs::temp_directory_path() / "raystep-live-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw InputError(pattern, "", "a folder for the traced pixels' files", "none could be made");
    folder_ = pattern;
  }
  return folder_;
}

TracedTree TreeWindows::trace(const LiveScene& live, int x, int y) {
  TracedTree t;
  t.x = x;
  t.y = y;
  const std::string name = "pixel-" + std::to_string(++traced_);
  t.scene = folder() + "/" + name + "-scene.json";
  t.tree = folder() + "/" + name + ".json";
  // The scene as it stands (its meshes and textures named from the new folder), so that the
  // inspector loads the very triangles the tree's hits name.
  save_scene_description(t.scene, live.description());
  const Tracer tracer(live.scene(), live.accelerator(), live.options(), live.textures());
  TraceHeader header{scene_path_for_tree(t.scene, t.tree), live.options(),
                     live.accelerator().name(),
                     "raystep-inspect --live (a click on pixel " + std::to_string(x) + "," +
                         std::to_string(y) + ")",
                     SphereTreeContent::tested};
  RayTreeWriter writer(t.tree, live.scene(), live.accelerator(), header);
  RayTreeRecorder recorder;
  RayCounts counts;
  const TracedPixel p = trace_pixel(tracer, x, y, live.options().antialias, recorder, counts);
  for (const RayTree& s : p.samples) t.rays += s.rays.size();
  writer.write_pixel(x, y, p.value, p.samples);
  writer.finish();
  return t;
}

void TreeWindows::open(const TracedTree& t) { children_.push_back(spawn({self(), t.tree})); }

int TreeWindows::print(const TracedTree& t, const std::string& screenshot) {
  std::vector<std::string> words = {self(), t.tree, "--print-panel"};
  if (!screenshot.empty()) {
    words.push_back("--screenshot");
    words.push_back(screenshot);
  }
  const pid_t pid = spawn(words);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

int TreeWindows::reap() {
  std::vector<int> open;
  for (int pid : children_) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == 0) open.push_back(pid);
  }
  children_ = open;
  return static_cast<int>(children_.size());
}

void TreeWindows::close_all() {
  for (int pid : children_) kill(pid, SIGTERM);
  for (int pid : children_) {
    int status = 0;
    waitpid(pid, &status, 0);
  }
  children_.clear();
}

}  // namespace raystep::inspect
