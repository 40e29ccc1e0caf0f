// The light types' names (scene/light.hpp): the scene file and the ray tree.
#include <gtest/gtest.h>

#include "scene/light.hpp"
#include "support/name_tables.hpp"

namespace raystep {
namespace {

TEST(LightTypeNames, AreTheSceneFormats) {
  EXPECT_EQ(light_type_names(), (std::vector<std::string>{"omni", "spot", "spot_falloff"}));
  EXPECT_EQ(quoted_alternatives(light_type_names()), "\"omni\", \"spot\" or \"spot_falloff\"");
}

TEST(LightTypeNames, RoundTripAndRefuseOthers) {
  test::expect_table_round_trips(kLightTypeNames, LightType::spot_falloff, light_type_name,
                                 parse_light_type);
  test::expect_parse_refuses(parse_light_type, "spot");
  EXPECT_EQ(parse_light_type("point"), std::nullopt);
}

}  // namespace
}  // namespace raystep
