// How the scene reader shows a wrong value in a message (describe_json): short, whatever the
// value's size or depth, since the value comes from the file.
#include "scene/json_reader.hpp"

#include <gtest/gtest.h>

namespace raystep {
namespace {

TEST(json_reader, a_value_is_described_briefly_however_deep_or_large) {
  // 10,000 levels: printing it whole (dump) would recurse 10,000 times and make 20 kB.
  nlohmann::json deep = nlohmann::json::array();
  for (int i = 0; i < 10000; ++i) deep = nlohmann::json::array({std::move(deep)});
  const std::string d = describe_json(deep);
  EXPECT_EQ(d, "array of 1: [[[[[...]]]]]");
  nlohmann::json wide = nlohmann::json::array();
  for (int i = 0; i < 1'000'000; ++i) wide.push_back(i);
  EXPECT_EQ(describe_json(wide).substr(0, 35), "array of 1000000: [0,1,2,3,4,5,6,7,");
  EXPECT_LE(describe_json(wide).size(), 60u);
  EXPECT_LE(describe_json(std::string(1'000'000, 's')).size(), 60u);
  nlohmann::json keyed = {{std::string(1'000'000, 'k'), 1}};
  EXPECT_LE(describe_json(keyed).size(), 60u);
  // Short values are shown whole, as before.
  EXPECT_EQ(describe_json(nlohmann::json::array({1, 2})), "array of 2: [1,2]");
  EXPECT_EQ(describe_json("abc"), "string \"abc\"");
  EXPECT_EQ(describe_json(nlohmann::json::object({{"a", true}})), "object {\"a\":true}");
}

TEST(json_reader, an_unknown_member_with_a_huge_name_warns_briefly) {
  nlohmann::json doc = {{std::string(1'000'000, 'k'), 1}};
  std::vector<std::string> warnings;
  const std::string file = "s.json";
  JsonReader(doc, "", file, &warnings).warn_unknown({"camera"});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_LT(warnings[0].size(), 200u);
  EXPECT_NE(warnings[0].find("(1000000 bytes)"), std::string::npos) << warnings[0];
}

}  // namespace
}  // namespace raystep
