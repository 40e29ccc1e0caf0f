// The texture filters' names (shading/texture.hpp): --texture-filter and the ray tree.
#include <gtest/gtest.h>

#include "shading/texture.hpp"
#include "support/name_tables.hpp"

namespace raystep {
namespace {

TEST(TextureFilterNames, AreTheCommandLines) {
  EXPECT_EQ(texture_filter_names(), (std::vector<std::string>{"nearest", "mipmap"}));
}

TEST(TextureFilterNames, RoundTripAndRefuseOthers) {
  test::expect_table_round_trips(kTextureFilterNames, TextureFilter::mipmap, texture_filter_name,
                                 parse_texture_filter);
  test::expect_parse_refuses(parse_texture_filter, "mipmap");
  EXPECT_EQ(parse_texture_filter("bilinear"), std::nullopt);
}

}  // namespace
}  // namespace raystep
