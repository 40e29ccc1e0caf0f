// Every scene the project ships validates against the documented JSON Schema, and so does a
// scene saved by raystep (the writer and the schema agree).
#include <gtest/gtest.h>

#include <filesystem>

#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

std::string validate(const std::string& file) {
  const auto r =
      test::run_command("/usr/bin/python3 " + test::source_path("tests/support/validate_json.py") +
                        " " + test::source_path("docs/scene.schema.json") + " " + file);
  return r.exit_code == 0 ? "" : r.output;
}

TEST(scene_schema, shipped_and_saved_scenes_validate) {
  std::vector<std::string> files = {test::source_path("scenes/showcase.json"),
                                    test::source_path("scenes/prism.json")};
  for (const auto& e : fs::directory_iterator(test::source_path("lessons"))) {
    if (fs::exists(e.path() / "scene.json")) files.push_back((e.path() / "scene.json").string());
  }
  const std::string dir = test::output_dir("scene_schema");
  const auto r = test::run_command(
      test::bin_path("raystep") + " render " + test::source_path("scenes/showcase.json") +
      " --width 8 --height 6 -q --turn-right 5 --rotate-y 10 --move-lights -o " + dir +
      "/x.png --save-scene " + dir + "/saved.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  files.push_back(dir + "/saved.json");
  // The prism's dispersion, as the writer writes it.
  const auto p = test::run_command(
      test::bin_path("raystep") + " render " + test::source_path("scenes/prism.json") +
      " --width 8 --height 6 -q -o " + dir + "/p.png --save-scene " + dir + "/saved-prism.json");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  files.push_back(dir + "/saved-prism.json");
  for (const auto& f : files) EXPECT_EQ(validate(f), "") << f;
  EXPECT_GE(files.size(), 10u);
}

}  // namespace
}  // namespace raystep
