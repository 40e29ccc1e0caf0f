// A CBOR ray tree cut short by a full disk, or bytes that are not a tree: the reader answers each
// with an InputError naming the file and the byte (or JSON pointer) where it went wrong, and
// raystep-inspect exits 2 with that message; a CBOR tree named .json is still read as CBOR.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "support/inspector.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"
#include "trace/tree_reader.hpp"

namespace raystep {
namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

class tree_bad_cbor : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::output_dir(std::string("tree_bad_cbor_") +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const std::string good = dir + "/good.cbor";
    const auto r = test::run_command(test::bin_path("raystep") + " trace " +
                                     test::source_path("lessons/01-primary-rays/scene.json") +
                                     " --pixel 3,3 --pixel 100,100 -o " + good);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    bytes = read_bytes(good);
    ASSERT_GT(bytes.size(), 100u);
  }
  std::string dir, bytes;
};

TEST_F(tree_bad_cbor, a_cbor_tree_is_told_by_its_content_not_its_name) {
  const TreeFile t = read_tree_file(write_bytes(dir + "/named-json.json", bytes));
  EXPECT_EQ(t.encoding, TreeEncoding::cbor);
  ASSERT_EQ(t.pixels.size(), 2u);
  EXPECT_EQ(t.pixels[1].x, 100);
  // And parse_tree (the fuzzer's way in) reads the same bytes the same.
  EXPECT_EQ(parse_tree(bytes, "bytes").pixels.size(), 2u);
}

TEST_F(tree_bad_cbor, broken_files_name_the_file_and_the_place) {
  // A map in which "format" comes twice: the first member of the file, repeated.
  const std::vector<uint8_t> format_key = nlohmann::json::to_cbor(nlohmann::json("format"));
  const std::vector<uint8_t> format_value =
      nlohmann::json::to_cbor(nlohmann::json("raystep-ray-tree"));
  std::string twice = bytes.substr(0, 1);
  twice.append(format_key.begin(), format_key.end());
  twice.append(format_value.begin(), format_value.end());
  twice += bytes.substr(1);
  struct Case {
    std::string name, content, place, found;
  };
  const std::vector<Case> cases = {
      {"truncated-half.cbor", bytes.substr(0, bytes.size() / 2), "at byte ",
       "unexpected end of input"},
      {"truncated-end.cbor", bytes.substr(0, bytes.size() - 1),
       "at byte " + std::to_string(bytes.size()), "unexpected end of input"},
      {"only-the-start.cbor", bytes.substr(0, 1), "at byte 2", "unexpected end of input"},
      {"trailing-garbage.cbor", bytes + "x", "at byte " + std::to_string(bytes.size() + 1),
       "expected end of input"},
      {"garbage.cbor", "\xBF\xFF\xFF\xFF garbage", "at byte ", "syntax error"},
      {"twice.cbor", twice, "at /format", "\"format\" again"},
      {"deep.cbor", "\xA1\x61\x61" + std::string(100000, '\x81') + "\x01", "at /a/0/0/0",
       "values nested at most 64 deep"},
      {"a-map-not-a-tree.cbor", "\xA1\x61\x61\x01", "at /",
       "a ray tree written by `raystep trace`"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write_bytes(dir + "/" + c.name, c.content);
    try {
      read_tree_file(path);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(e.file(), path);
      EXPECT_NE(message.find(c.place), std::string::npos) << message;
      EXPECT_NE(message.find(c.found), std::string::npos) << message;
    }
    if (test::inspector_built()) {
      const auto r =
          test::run_command(test::inspect_program() + " " + path + " --export-vtp " + dir + "/vtp");
      EXPECT_EQ(r.exit_code, 2) << r.output;
      EXPECT_NE(r.output.find(path + ": " + c.place), std::string::npos) << r.output;
    }
  }
}

// The lessons' check (raystep-student compare-trees) reads CBOR trees too.
TEST_F(tree_bad_cbor, compare_trees_reads_cbor_and_names_a_broken_one) {
  const std::string json = dir + "/good.json";
  auto r = test::run_command(test::bin_path("raystep") + " trace " +
                             test::source_path("lessons/01-primary-rays/scene.json") +
                             " --pixel 3,3 --pixel 100,100 -o " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string student = test::bin_path("raystep-student") + " compare-trees ";
  r = test::run_command(student + dir + "/good.cbor " + json);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("equal"), std::string::npos) << r.output;
  const std::string cut = write_bytes(dir + "/cut.cbor", bytes.substr(0, bytes.size() / 2));
  r = test::run_command(student + cut + " " + json);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(cut + ": at byte "), std::string::npos) << r.output;
  const std::string deep =
      write_bytes(dir + "/deep.cbor", "\xA1\x61\x61" + std::string(100000, '\x81') + "\x01");
  r = test::run_command(student + deep + " " + json);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nested at most 64 deep"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace raystep
