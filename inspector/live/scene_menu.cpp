#include "live/scene_menu.hpp"

#include <algorithm>
#include <filesystem>

#include "scene/random_triangles_scene.hpp"
#include "scene/scene_json.hpp"

namespace raystep::inspect {

namespace fs = std::filesystem;

namespace {

// The random triangles' seed: any fixed number, so that a count always makes the same scene.
constexpr uint32_t kTriangleSeed = 1;
constexpr int kMaxTriangles = 1 << 20;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code e1, e2;
  return fs::equivalent(a, b, e1) && !e1 && !e2;
}

}  // namespace

std::string scenes_root() {
  if (fs::is_directory("lessons") && fs::is_directory("scenes")) return ".";
#ifdef RAYSTEP_SOURCE_DIR
  return RAYSTEP_SOURCE_DIR;
#else
  return ".";
#endif
}

SceneMenu::SceneMenu(const std::string& opened, const std::string& root) {
  entries_.push_back({"the scene opened: " + opened, opened});
  std::vector<std::string> lessons;
  std::error_code error;
  for (const auto& folder : fs::directory_iterator(fs::path(root) / "lessons", error)) {
    if (!folder.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(folder.path(), error)) {
      const std::string name = file.path().filename().string();
      if (name.rfind("scene", 0) == 0 && file.path().extension() == ".json")
        lessons.push_back(file.path().lexically_normal().string());
    }
  }
  std::sort(lessons.begin(), lessons.end());
  lessons.push_back((fs::path(root) / "scenes" / "showcase.json").lexically_normal().string());
  for (const auto& path : lessons) {
    if (!fs::is_regular_file(path) || same_file(path, opened)) continue;
    const fs::path p(path);
    const std::string label = p.parent_path().filename().string() == "scenes"
                                  ? "the showcase (" + p.filename().string() + ")"
                                  : "lesson " + p.parent_path().filename().string();
    entries_.push_back({label, path});
  }
  entries_.push_back({"random triangles (keys * and / double and halve them)", ""});
}

int SceneMenu::step(int by) {
  const int n = static_cast<int>(entries_.size());
  current_ = ((current_ + by) % n + n) % n;
  return current_;
}

void SceneMenu::scale_triangles(int by) {
  triangles_ = std::clamp(by > 0 ? triangles_ * 2 : triangles_ / 2, 1, kMaxTriangles);
}

SceneDescription SceneMenu::load() const {
  if (!random_triangles()) return load_scene_description(entries_[current_].path);
  RandomTriangleOptions options;
  options.width = 480;  // small: the live mode's point is the change, not the pixels
  options.height = 360;
  return random_triangles_scene(triangles_, kTriangleSeed, options);
}

std::string SceneMenu::label() const {
  if (random_triangles()) return std::to_string(triangles_) + " random triangles";
  return entries_[current_].path;
}

std::string SceneMenu::text() const {
  std::string s = "scenes (m next, M previous):\n";
  for (size_t i = 0; i < entries_.size(); ++i) {
    s += std::string(static_cast<int>(i) == current_ ? "> " : "  ") + std::to_string(i + 1) + "  " +
         entries_[i].label + "\n";
  }
  s.pop_back();
  return s;
}

}  // namespace raystep::inspect
