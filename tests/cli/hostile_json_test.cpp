// JSON written to break the readers, run through every program that reads JSON: raystep
// (scenes), raystep-inspect (ray trees) and raystep-student compare-trees (two trees). Each must
// answer with exit code 2 and a short message at the right place, never a crash.
#include <gtest/gtest.h>

#include <array>
#include <fstream>

#include "support/inspector.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

struct Hostile {
  std::string name, text, place;
};

// A scene that is valid up to the point where each case breaks it.
std::vector<Hostile> hostile_scenes() {
  const std::string head = "{\"format\": \"raystep-scene\", \"version\": 1,\n\"camera\": ";
  return {
      {"deep-in-member.json", head + std::string(60000, '[') + "\n}",
       "line 2, column 74 (/camera/0/0"},
      {"deep-document.json", std::string(200000, '['), "line 1, column 65"},
      {"deep-object.json",
       head +
           [] {
             std::string s;
             for (int i = 0; i < 50000; ++i) s += "{\"a\":";
             return s;
           }(),
       "(/camera/a/a/a"},
      {"long-unknown-key.json",
       "{\"" + std::string(5'000'000, 'x') + "\": 1, \"" + std::string(5'000'000, 'x') + "\": 2}",
       "line 1, column 5000009"},
  };
}

TEST(hostile_json, scenes_are_refused_at_their_place_without_a_crash) {
  const std::string dir = test::output_dir("hostile_json");
  for (const auto& c : hostile_scenes()) {
    SCOPED_TRACE(c.name);
    const std::string scene = write(dir + "/" + c.name, c.text);
    for (const std::string& command :
         {"render " + scene + " -o " + dir + "/image.png",
          "trace " + scene + " --pixel 1,1 -o " + dir + "/tree.json"}) {
      const auto r = test::run_command(test::bin_path("raystep") + " " + command);
      EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 500);
      EXPECT_NE(r.output.find("error: " + scene + ": at "), std::string::npos)
          << r.output.substr(0, 500);
      EXPECT_NE(r.output.find(c.place), std::string::npos) << r.output.substr(0, 500);
      EXPECT_LT(r.output.size(), 1000u) << "a message must not grow with the input";
      EXPECT_FALSE(std::filesystem::exists(dir + "/image.png"));
      EXPECT_FALSE(std::filesystem::exists(dir + "/tree.json"));
    }
  }
}

TEST(hostile_json, an_unknown_field_with_a_huge_name_warns_in_one_short_line) {
  const std::string dir = test::output_dir("hostile_json_warning");
  std::ifstream in(test::source_path("lessons/01-primary-rays/scene.json"));
  std::string scene((std::istreambuf_iterator<char>(in)), {});
  scene.insert(scene.find('{') + 1, "\"" + std::string(20'000'000, 'k') + "\": 1,");
  write(dir + "/scene.json", scene);
  const auto r = test::run_command(test::bin_path("raystep") + " render " + dir +
                                   "/scene.json --width 8 --height 6 -q -o " + dir + "/a.png");
  EXPECT_EQ(r.exit_code, 0) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("(20000000 bytes)\" ignored"), std::string::npos)
      << r.output.substr(0, 500);
  EXPECT_LT(r.output.size(), 1000u);
}

// The ray-tree readers: a real tree, then broken the same ways.
class hostile_trees : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder per test: output_dir empties its folder, and ctest runs these tests in parallel.
    dir = test::output_dir(std::string("hostile_trees_") +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    good = dir + "/good.json";
    const auto r = test::run_command(test::bin_path("raystep") + " trace " +
                                     test::source_path("lessons/01-primary-rays/scene.json") +
                                     " --pixel 3,3 -o " + good);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(good);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string broken(const std::string& name, const std::string& member, const std::string& value) {
    std::string t = text;
    const auto at = t.find("\"" + member + "\":");
    EXPECT_NE(at, std::string::npos) << member;
    t.insert(at, "\"" + member + "\": " + value + ",\n");
    return write(dir + "/" + name, t);
  }
  std::string dir, good, text;
};

TEST_F(hostile_trees, the_inspector_and_compare_trees_refuse_them_at_their_place) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {broken("deep.json", "scene", std::string(100000, '[')), "(/scene/0/0/0"},
      {broken("huge-number.json", "scene", "1e400"), "found 1e400"},
      {broken("twice.json", "scene", "\"again\""), "\"scene\" a second time"},
  };
  for (const auto& [file, place] : cases) {
    SCOPED_TRACE(file);
    if (test::inspector_built()) {
      const auto r =
          test::run_command(test::inspect_program() + " " + file + " --export-vtp " + dir + "/vtp");
      EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 500);
      EXPECT_NE(r.output.find(file + ": at line"), std::string::npos) << r.output.substr(0, 500);
      EXPECT_NE(r.output.find(place), std::string::npos) << r.output.substr(0, 500);
    }
    const auto s = test::run_command(test::bin_path("raystep-student") + " compare-trees " + good +
                                     " " + file);
    EXPECT_EQ(s.exit_code, 2) << s.output.substr(0, 500);
    EXPECT_NE(s.output.find(place), std::string::npos) << s.output.substr(0, 500);
  }
}

// Whole numbers beyond every integer type the reader might convert them to: each is refused at
// its pointer, not thrown out of the parser as a raw json.exception (the inspector's reader,
// engine/trace/tree_reader.hpp).
TEST_F(hostile_trees, numbers_beyond_their_range_are_refused_at_their_place) {
  REQUIRE_INSPECTOR();
  // Header members as the writer indents them, a pixel's rays on one line.
  const std::vector<std::array<std::string, 4>> cases = {
      {"u64-width.json", "\"width\": 320", "\"width\": 18446744073709551615", "/image/width"},
      {"float-width.json", "\"width\": 320", "\"width\": 1e30", "/image/width"},
      {"u64-generation.json", "\"generation\":0", "\"generation\":18446744073709551615",
       "/pixels/0/samples/0/rays/0/generation"},
      {"below-i64-id.json", "\"id\":0", "\"id\":-9223372036854775809",
       "/pixels/0/samples/0/rays/0/id"},
  };
  for (const auto& [name, from, to, place] : cases) {
    SCOPED_TRACE(name);
    std::string t = text;
    const auto at = t.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    const std::string file = write(dir + "/" + name, t);
    const auto r =
        test::run_command(test::inspect_program() + " " + file + " --export-vtp " + dir + "/vtp");
    EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 500);
    EXPECT_NE(r.output.find("at " + place + ": expected a whole number"), std::string::npos)
        << r.output.substr(0, 500);
    EXPECT_EQ(r.output.find("json.exception"), std::string::npos) << r.output.substr(0, 500);
  }
}

// Strings of megabytes and numbers beyond every integer type, where the readers take them on
// trust: the scene's path (opened, and named in messages) and a ray's id and kind (named when
// compare-trees says where two trees part). Each message stays short and names its place.
TEST_F(hostile_trees, long_strings_and_huge_numbers_make_short_messages) {
  auto replaced = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    return write(dir + "/" + name, t);
  };
  const std::string huge(5 << 20, 'k');
  const auto scene_at = text.find("\"scene\": \"");
  ASSERT_NE(scene_at, std::string::npos);
  const auto scene_end = text.find('"', scene_at + 10);
  const std::string long_scene =
      replaced("long-scene.json", text.substr(scene_at, scene_end + 1 - scene_at),
               "\"scene\": \"" + huge + "\"");
  if (test::inspector_built()) {
    const auto r = test::run_command(test::inspect_program() + " " + long_scene + " --export-vtp " +
                                     dir + "/vtp");
    EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 500);
    EXPECT_LT(r.output.size(), 2000u) << r.output.substr(0, 500);
    EXPECT_NE(r.output.find("at /scene: expected a file name of at most"), std::string::npos)
        << r.output.substr(0, 500);
  }
  // The student's tree parts from the engine's at ray 0, whose kind and id are the odd ones.
  const std::string odd = replaced("odd-ray.json", "\"id\":0,", "\"id\":-9223372036854775809,");
  std::ifstream in(odd);
  std::string t(std::istreambuf_iterator<char>(in), {});
  const auto kind = t.find("\"kind\":\"primary\"");
  ASSERT_NE(kind, std::string::npos);
  t.replace(kind, 16, "\"kind\":\"" + huge + "\"");
  write(odd, t);
  const auto s =
      test::run_command(test::bin_path("raystep-student") + " compare-trees " + odd + " " + good);
  EXPECT_EQ(s.exit_code, 1) << s.output.substr(0, 500);  // they part: not an error
  EXPECT_LT(s.output.size(), 2000u) << s.output.substr(0, 500);
  EXPECT_NE(s.output.find("ray trees part at ray 0"), std::string::npos) << s.output.substr(0, 500);
  EXPECT_EQ(s.output.find("json.exception"), std::string::npos) << s.output.substr(0, 500);
}

// Not files at all: a device that never ends is refused by what it is, before any byte is read.
TEST(hostile_trees_files, a_device_as_a_tree_is_refused_at_once) {
  if (test::inspector_built()) {
    const auto r = test::run_command(test::inspect_program() + " /dev/zero --export-vtp " +
                                     test::output_dir("hostile_tree_device"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("/dev/zero: expected a ray-tree file"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("found a character device"), std::string::npos) << r.output;
  }
  const auto s =
      test::run_command(test::bin_path("raystep-student") + " compare-trees /dev/zero /dev/zero");
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_NE(s.output.find("found a character device"), std::string::npos) << s.output;
}

}  // namespace
}  // namespace raystep
