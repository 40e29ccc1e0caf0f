#pragma once
// A click on the live image traces that pixel and shows its tree in 3-D (docs/live.md#a-pixels-
// tree): the pixel is traced by the engine's trace_pixel in the scene as it is now, written as a
// ray tree beside a copy of the scene (the files `raystep trace` and --save-scene would write),
// and the inspector opens them -- raystep-inspect TREE, in a window and a process of its own, so
// that the live window goes on answering, whatever VTK's event loop does with two windows. Its q
// (or the live window's Esc) closes it. Headless, the inspector is run on the files and waited
// for, printing its panel.
#include <string>
#include <vector>

#include "live/live_scene.hpp"

namespace raystep::inspect {

struct TracedTree {
  int x = 0, y = 0;
  size_t rays = 0;
  std::string tree, scene;  // the files written
};

class TreeWindows {
 public:
  TreeWindows() = default;
  // Closes the windows it opened and removes its files.
  ~TreeWindows();
  TreeWindows(const TreeWindows&) = delete;
  TreeWindows& operator=(const TreeWindows&) = delete;

  // Traces pixel (x, y) of the scene as it is now and writes its files.
  TracedTree trace(const LiveScene& live, int x, int y);
  // Opens the inspector on `t` in its own window, without waiting.
  void open(const TracedTree& t);
  // Headless: runs the inspector on `t` with --print-panel (and --screenshot when given), waits
  // for it, and returns its exit code; what it prints goes to this program's output.
  int print(const TracedTree& t, const std::string& screenshot);
  // Forgets the windows closed since; how many are open.
  int reap();
  // Closes every window it opened.
  void close_all();

 private:
  std::string folder();
  std::string folder_;
  std::vector<int> children_;  // process ids
  int traced_ = 0;
};

}  // namespace raystep::inspect
