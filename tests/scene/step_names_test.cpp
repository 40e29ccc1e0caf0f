// The names of a scene file's transform steps and camera moves (scene/description.hpp): each
// is the key of a one-member object, {"rotate_y": 30} or {"turn_right": 10}.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/description.hpp"
#include "scene/scene_json.hpp"
#include "support/name_tables.hpp"

namespace raystep {
namespace {

TEST(TransformStepNames, AreTheSceneFormats) {
  EXPECT_EQ(names_in(kTransformStepNames),
            (std::vector<std::string>{"scale", "rotate_x", "rotate_y", "rotate_z", "translate"}));
}

TEST(TransformStepNames, RoundTripAndRefuseOthers) {
  const auto name_of = [](TransformStep::Kind k) { return name_in(kTransformStepNames, k); };
  const auto parse = [](std::string_view n) { return value_in(kTransformStepNames, n); };
  test::expect_table_round_trips(kTransformStepNames, TransformStep::Kind::translate, name_of,
                                 parse);
  test::expect_parse_refuses(parse, "rotate_x");
}

TEST(CameraMoveNames, AreTheSceneFormats) {
  EXPECT_EQ(names_in(kCameraMoveNames),
            (std::vector<std::string>{"turn_right", "turn_up", "roll", "move_right", "move_up",
                                      "move_forward"}));
}

TEST(CameraMoveNames, RoundTripAndRefuseOthers) {
  const auto name_of = [](CameraMove::Kind k) { return name_in(kCameraMoveNames, k); };
  const auto parse = [](std::string_view n) { return value_in(kCameraMoveNames, n); };
  test::expect_table_round_trips(kCameraMoveNames, CameraMove::Kind::move_forward, name_of, parse);
  test::expect_parse_refuses(parse, "roll");
}

// A scene with one object (transformed by `step`) and a camera (moved by `move`).
std::string scene_with(const std::string& step, const std::string& move) {
  return R"({ "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "width": 8, "height": 8,
                "moves": [ )" +
         move + R"( ] },
    "materials": [ { "name": "m" } ],
    "objects": [ { "shape": { "type": "sphere", "center": [0, 0, 0], "radius": 1 },
                   "material": "m", "transform": [ )" +
         step + R"( ] } ] })";
}

TEST(StepNames, EveryNameIsReadAndWrittenBack) {
  for (const auto& [kind, name] : kTransformStepNames) {
    const std::string value = kind == TransformStep::Kind::rotate_x ||
                                      kind == TransformStep::Kind::rotate_y ||
                                      kind == TransformStep::Kind::rotate_z
                                  ? "30"
                                  : "[1, 2, 3]";
    const auto d = parse_scene_description(
        scene_with("{ \"" + std::string(name) + "\": " + value + " }", ""), "s.json");
    ASSERT_EQ(d.objects[0].transform.size(), 1u) << name;
    EXPECT_EQ(d.objects[0].transform[0].kind, kind) << name;
    EXPECT_NE(scene_description_to_json(d).find("\"" + std::string(name) + "\""), std::string::npos)
        << name;
  }
  for (const auto& [kind, name] : kCameraMoveNames) {
    const auto d =
        parse_scene_description(scene_with("", "{ \"" + std::string(name) + "\": 2 }"), "s.json");
    ASSERT_EQ(d.camera.moves.size(), 1u) << name;
    EXPECT_EQ(d.camera.moves[0].kind, kind) << name;
    EXPECT_NE(scene_description_to_json(d).find("\"" + std::string(name) + "\""), std::string::npos)
        << name;
  }
}

// The messages list the names as they always have.
TEST(StepNames, AnUnknownNameIsAnErrorListingTheNames) {
  try {
    parse_scene_description(scene_with("{ \"shear\": 1 }", ""), "s.json");
    ADD_FAILURE() << "a shear step was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "/objects/0/transform/0");
    EXPECT_EQ(e.expected(),
              "one of \"scale\", \"rotate_x\", \"rotate_y\", \"rotate_z\", \"translate\"");
    EXPECT_EQ(e.found(), "\"shear\"");
  }
  try {
    parse_scene_description(scene_with("", "{ \"turn_left\": 1 }"), "s.json");
    ADD_FAILURE() << "a turn_left move was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "/camera/moves/0");
    EXPECT_EQ(e.expected(),
              "one of \"turn_right\", \"turn_up\", \"roll\", \"move_right\", \"move_up\", "
              "\"move_forward\"");
    EXPECT_EQ(e.found(), "\"turn_left\"");
  }
}

}  // namespace
}  // namespace raystep
