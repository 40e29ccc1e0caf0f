#pragma once
// The built-in scenes of the live window (docs/live.md#the-scene-menu): the scene opened, every
// lesson's scene (lessons/*/scene*.json), the showcase, and the random triangles of the
// coursework's timing experiments, whose count the keys double and halve. No VTK.
#include <string>
#include <vector>

#include "scene/description.hpp"

namespace raystep::inspect {

struct MenuEntry {
  std::string label;  // as the menu shows it
  std::string path;   // the scene file; "" for the random triangles
};

class SceneMenu {
 public:
  // `opened` is the scene given on the command line; `root` the folder that holds lessons/ and
  // scenes/ (entries whose files are missing are left out).
  SceneMenu(const std::string& opened, const std::string& root);

  const std::vector<MenuEntry>& entries() const { return entries_; }
  int current() const { return current_; }
  // The entry `by` places on (+1 next, -1 previous), wrapping round; it becomes current.
  int step(int by);
  bool random_triangles() const { return entries_[current_].path.empty(); }
  int triangle_count() const { return triangles_; }
  // Doubles (`by` > 0) or halves the random triangles' count, within 1 to 2^20.
  void scale_triangles(int by);
  // The current entry's scene: the file read, or the random triangles made.
  SceneDescription load() const;
  std::string label() const;
  // The menu as numbered lines, the current one marked.
  std::string text() const;

 private:
  std::vector<MenuEntry> entries_;
  int current_ = 0;
  int triangles_ = 1000;
};

// The folder of the repository's scenes: the current folder when it has lessons/, else the
// sources this program was built from.
std::string scenes_root();

}  // namespace raystep::inspect
