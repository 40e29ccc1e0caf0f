#include "trace/scene_reference.hpp"

#include <filesystem>
#include <system_error>

namespace raystep {

namespace fs = std::filesystem;

std::string scene_path_for_tree(const std::string& scene_path, const std::string& tree_path) {
  const fs::path scene(scene_path);
  if (scene.is_absolute() || scene.empty()) return scene_path;
  std::error_code error;
  const fs::path absolute_scene = fs::absolute(scene, error).lexically_normal();
  const fs::path tree_folder = fs::absolute(fs::path(tree_path), error).parent_path();
  if (error) return scene_path;
  // The folders compared as the file system resolves them (symlinks followed), so that the
  // path leads there whichever way the tree's folder was reached; the file name as given.
  const fs::path folder = fs::relative(absolute_scene.parent_path(), tree_folder, error);
  if (error || folder.empty()) return absolute_scene.string();
  return (folder == "." ? absolute_scene.filename() : folder / absolute_scene.filename()).string();
}

std::string scene_path_from_tree(const std::string& recorded, const std::string& tree_path) {
  const fs::path scene(recorded);
  if (scene.is_absolute() || scene.empty()) return recorded;
  return (fs::path(tree_path).parent_path() / scene).string();
}

}  // namespace raystep
