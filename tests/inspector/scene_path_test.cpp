// A tree traced in one folder is opened by the inspector from another: the tree records its
// scene relative to itself (docs/ray-tree-format.md, "scene"), not to where raystep ran.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/inspector.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;
using test::shell_quote;

TEST(InspectScenePath, ATreeTracedInOneFolderFindsItsSceneFromAnother) {
  REQUIRE_INSPECTOR();
  const fs::path root = test::output_dir("inspect_scene_path");
  fs::create_directories(root / "project" / "scenes");
  fs::create_directories(root / "project" / "out");
  fs::create_directories(root / "elsewhere");
  fs::copy_file(test::source_path("lessons/01-primary-rays/scene.json"),
                root / "project" / "scenes" / "l1.json");
  // Traced from the project's folder, with paths relative to it.
  const auto traced = test::run_command("cd " + shell_quote((root / "project").string()) + " && " +
                                        shell_quote(test::bin_path("raystep")) +
                                        " trace scenes/l1.json --pixel 90,110 -o out/t.json");
  ASSERT_EQ(traced.exit_code, 0) << traced.output;
  nlohmann::json tree;
  std::ifstream(root / "project" / "out" / "t.json") >> tree;
  EXPECT_EQ(tree["scene"], "../scenes/l1.json");
  // Opened from another folder: the scene is found beside the tree, not in the current folder.
  const auto opened =
      test::run_command("cd " + shell_quote((root / "elsewhere").string()) + " && " +
                        test::inspect_program() + " ../project/out/t.json --export-vtp vtp");
  EXPECT_EQ(opened.exit_code, 0) << opened.output;
  EXPECT_TRUE(fs::exists(root / "elsewhere" / "vtp")) << opened.output;
}

}  // namespace
}  // namespace raystep
