// The kinds of ray as the ray tree and the inspector's --kind spell them
// (render/ray_observer.hpp).
#include <gtest/gtest.h>

#include "render/ray_observer.hpp"
#include "support/name_tables.hpp"

namespace raystep {
namespace {

TEST(RayKindNames, AreTheTreeFormats) {
  EXPECT_EQ(ray_kind_names(),
            (std::vector<std::string>{"primary", "reflected", "refracted", "shadow"}));
}

TEST(RayKindNames, RoundTripAndRefuseOthers) {
  test::expect_table_round_trips(kRayKindNames, RayKind::shadow, ray_kind_name, parse_ray_kind);
  test::expect_parse_refuses(parse_ray_kind, "refracted");
  EXPECT_EQ(parse_ray_kind("transmitted"), std::nullopt);
}

}  // namespace
}  // namespace raystep
