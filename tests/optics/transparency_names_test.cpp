// The transparency models' names (optics/transparency.hpp): --transparency and the ray tree.
#include <gtest/gtest.h>

#include "optics/transparency.hpp"
#include "support/name_tables.hpp"

namespace raystep {
namespace {

TEST(TransparencyNames, AreTheCommandLines) {
  EXPECT_EQ(transparency_names(), (std::vector<std::string>{"simple", "refraction"}));
}

TEST(TransparencyNames, RoundTripAndRefuseOthers) {
  test::expect_table_round_trips(kTransparencyNames, TransparencyModel::refraction,
                                 transparency_name, parse_transparency);
  test::expect_parse_refuses(parse_transparency, "simple");
}

}  // namespace
}  // namespace raystep
