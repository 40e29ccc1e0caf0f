// The stages' names (render/stage.hpp): --stage, the ray tree and the lessons spell them so.
#include <gtest/gtest.h>

#include "render/stage.hpp"
#include "support/name_tables.hpp"

namespace raystep {
namespace {

TEST(StageNames, AreTheLessonsInOrder) {
  EXPECT_EQ(stage_names(),
            (std::vector<std::string>{"primary", "frames", "reflection", "refraction", "shading",
                                      "shadows", "hierarchies"}));
}

TEST(StageNames, RoundTripAndRefuseOthers) {
  test::expect_table_round_trips(kStageNames, Stage::hierarchies, stage_name, parse_stage);
  test::expect_parse_refuses(parse_stage, "shadows");
}

}  // namespace
}  // namespace raystep
