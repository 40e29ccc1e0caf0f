// A ray tree names its scene relative to the tree's own folder (trace/scene_reference.hpp), so
// that the inspector finds it from wherever it runs.
#include "trace/scene_reference.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/paths.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

// Runs the body with the current folder set to `folder`, as `raystep trace` run from there.
class InFolder {
 public:
  explicit InFolder(const fs::path& folder) : before_(fs::current_path()) {
    fs::current_path(folder);
  }
  ~InFolder() { fs::current_path(before_); }

 private:
  fs::path before_;
};

TEST(scene_reference, a_relative_scene_is_recorded_from_the_trees_folder) {
  const fs::path root = test::output_dir("scene_reference_relative");
  fs::create_directories(root / "scenes");
  fs::create_directories(root / "out" / "trees");
  std::ofstream(root / "scenes" / "s.json") << "{}";
  const InFolder here(root);
  EXPECT_EQ(scene_path_for_tree("scenes/s.json", "out/trees/t.json"), "../../scenes/s.json");
  EXPECT_EQ(scene_path_for_tree("scenes/s.json", "scenes/t.json"), "s.json");
  EXPECT_EQ(scene_path_for_tree("./scenes/../scenes/s.json", "t.json"), "scenes/s.json");
  // The tree's folder given absolute, the scene relative: still a path between the two.
  EXPECT_EQ(scene_path_for_tree("scenes/s.json", (root / "out" / "t.json").string()),
            "../scenes/s.json");
  // And back: from any folder, the recorded path and the tree's path lead to the scene.
  const std::string recorded = scene_path_for_tree("scenes/s.json", "out/trees/t.json");
  const InFolder elsewhere(root / "scenes");
  EXPECT_TRUE(fs::equivalent(scene_path_from_tree(recorded, "../out/trees/t.json"), "s.json"));
}

TEST(scene_reference, an_absolute_scene_stays_absolute) {
  EXPECT_EQ(scene_path_for_tree("/data/scenes/s.json", "out/t.json"), "/data/scenes/s.json");
  EXPECT_EQ(scene_path_from_tree("/data/scenes/s.json", "out/t.json"), "/data/scenes/s.json");
}

TEST(scene_reference, a_recorded_relative_path_is_read_from_the_trees_folder) {
  EXPECT_EQ(scene_path_from_tree("../scenes/s.json", "out/t.json"), "out/../scenes/s.json");
  EXPECT_EQ(scene_path_from_tree("s.json", "t.json"), "s.json");
  EXPECT_EQ(scene_path_from_tree("", "out/t.json"), "");
}

}  // namespace
}  // namespace raystep
