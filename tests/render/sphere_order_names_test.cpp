// --sphere-order and the ray tree's "sphere_order" (render/options.hpp): the names of
// RenderOptions::sphere_tree_nearest_first.
#include <gtest/gtest.h>

#include "render/options.hpp"
#include "support/name_tables.hpp"

namespace raystep {
namespace {

TEST(SphereOrderNames, NameBothOrders) {
  EXPECT_EQ(sphere_order_names(), (std::vector<std::string>{"original", "nearest-first"}));
  EXPECT_STREQ(sphere_order_name(false), "original");
  EXPECT_STREQ(sphere_order_name(true), "nearest-first");
  EXPECT_STREQ(sphere_order_name(RenderOptions{}.sphere_tree_nearest_first), "nearest-first");
}

TEST(SphereOrderNames, RoundTripAndRefuseOthers) {
  for (const bool nearest_first : {false, true})
    EXPECT_EQ(parse_sphere_order(sphere_order_name(nearest_first)), nearest_first);
  test::expect_parse_refuses(parse_sphere_order, "nearest-first");
  EXPECT_EQ(parse_sphere_order("nearest_first"), std::nullopt);
}

}  // namespace
}  // namespace raystep
