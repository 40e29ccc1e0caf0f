// The text checks that run before the JSON parser (core/json_text_check.hpp): each problem is
// found at its own line and column, whatever the file's size or depth.
#include "core/json_text_check.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

// The message of the error check_json_text throws, or "" when the text passes.
std::string problem(const std::string& text, int depth = kMaxSceneJsonDepth) {
  try {
    check_json_text(text, "t.json", depth);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(json_text_check, every_shipped_scene_passes) {
  namespace fs = std::filesystem;
  int checked = 0;
  for (const char* folder : {"scenes", "lessons"}) {
    for (const auto& e : fs::recursive_directory_iterator(test::source_path(folder))) {
      if (e.path().extension() != ".json") continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      EXPECT_EQ(problem(text.str()), "") << e.path();
      ++checked;
    }
  }
  EXPECT_GE(checked, 8);
}

TEST(json_text_check, nesting_is_bounded_at_its_place) {
  // 200,000 levels: a recursive reader would overflow the stack; the scan stops at level 65.
  const std::string deep(200000, '[');
  const std::string m = problem(deep);
  EXPECT_NE(m.find("t.json: at line 1, column 65"), std::string::npos) << m;
  EXPECT_NE(m.find("nested at most 64 deep"), std::string::npos) << m;
  EXPECT_LT(m.size(), 400u) << "the message must not grow with the input";
  // Inside a member, the pointer says where.
  const std::string member = "{\n  \"camera\": " + std::string(60000, '[') + "\n}";
  const std::string m2 = problem(member);
  EXPECT_NE(m2.find("at line 2, column 76 (/camera/0/0/0"), std::string::npos) << m2;
  // Exactly the limit is allowed.
  EXPECT_EQ(problem(std::string(64, '[') + std::string(64, ']')), "");
}

TEST(json_text_check, a_nul_byte_is_refused_where_it_is) {
  std::string text = "{\"a\": 1}\n";
  text += '\0';
  text += "{\"ignored\": true}";
  const std::string m = problem(text);
  EXPECT_NE(m.find("at line 2, column 1"), std::string::npos) << m;
  EXPECT_NE(m.find("found a NUL byte"), std::string::npos) << m;
  std::string in_string = "{\"a\": \"x";
  in_string += '\0';
  in_string += "y\"}";
  EXPECT_NE(problem(in_string).find("NUL byte inside a string"), std::string::npos);
}

TEST(json_text_check, utf16_and_utf32_are_named) {
  const std::string le_bom("\xFF\xFE{\0}\0", 6);
  EXPECT_NE(problem(le_bom).find("found UTF-16 text (little-endian, with a byte-order mark)"),
            std::string::npos);
  const std::string be("\0{\0}", 4);
  EXPECT_NE(problem(be).find("found UTF-16 text (big-endian)"), std::string::npos);
  const std::string le("{\0}\0", 4);
  EXPECT_NE(problem(le).find("expected UTF-8 text"), std::string::npos);
  const std::string utf32("\xFF\xFE\0\0{\0\0\0", 8);
  EXPECT_NE(problem(utf32).find("UTF-32"), std::string::npos);
}

TEST(json_text_check, a_member_given_twice_is_refused) {
  const std::string text =
      "{\n  \"camera\": {},\n  \"objects\": [{\"a\": 1, \"b\": 2}],\n  \"camera\": {}\n}";
  const std::string m = problem(text);
  EXPECT_NE(m.find("at line 4, column 3"), std::string::npos) << m;
  EXPECT_NE(m.find("each member name once"), std::string::npos) << m;
  EXPECT_NE(m.find("\"camera\" a second time"), std::string::npos) << m;
  // The same name spelt with an escape is the same name to the parser.
  EXPECT_NE(problem("{\"camera\": 1, \"\\u0063amera\": 2}").find("a second time"),
            std::string::npos);
  // The same name in different objects, or as a value, is fine.
  EXPECT_EQ(problem("{\"a\": {\"a\": \"a\"}, \"b\": [{\"a\": 1}, {\"a\": 2}]}"), "");
  // The pointer names the object that has the repeat.
  EXPECT_NE(problem("{\"objects\": [{}, {\"m\": 1, \"m\": 2}]}").find("(/objects/1/m)"),
            std::string::npos);
}

TEST(json_text_check, a_huge_number_is_found_at_its_own_place) {
  // The same text two lines up, inside a string, is not the number.
  const std::string text = "{\n  \"name\": \"1e400\",\n  \"x\": [0,\n    1e400]\n}";
  const std::string m = problem(text);
  EXPECT_NE(m.find("at line 4, column 5 (/x/1)"), std::string::npos) << m;
  EXPECT_NE(m.find("found 1e400"), std::string::npos) << m;
  EXPECT_NE(problem("[" + std::string(400, '9') + "]").find("a number that fits in a double"),
            std::string::npos);
  EXPECT_NE(problem("[-2E+309]").find("found -2E+309"), std::string::npos);
  // Large, small and underflowing numbers that a double holds (or rounds to 0) pass.
  EXPECT_EQ(problem("[1.7e308, -1e-400, 0.1e309, 1e-5, 123456789012345678901234567890]"), "");
}

TEST(json_text_check, a_long_member_name_makes_a_short_message) {
  const std::string name(10'000'000, 'k');
  const std::string m = problem("{\"" + name + "\": 1, \"" + name + "\": 2}");
  EXPECT_NE(m.find("(10000000 bytes)"), std::string::npos) << m.substr(0, 300);
  EXPECT_LT(m.size(), 400u);
}

TEST(json_text_check, text_that_is_not_json_is_left_to_the_parser) {
  for (const std::string text : {"", "{", "[1, 2", "\"open", "}", "[}", "{\"a\" 1}", "nul"}) {
    EXPECT_EQ(problem(text), "") << text;
  }
}

}  // namespace
}  // namespace raystep
