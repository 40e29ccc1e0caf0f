// The original's camera and scene moves (SPEC 8) work the same from the scene file and from
// the command line, and survive a save/load round trip.
#include "scene/moves.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/image.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

const char* kScene = R"({
  "format": "raystep-scene", "version": 1,
  "camera": { "position": [0, 1, 5], "look_at": [0, 0.5, 0], "width": 48, "height": 36 MOVES },
  "lights": [ { "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cone_degrees": 40 } ],
  "materials": [ { "name": "m" } ],
  "objects": [ { "name": "ball", "shape": { "type": "sphere", "center": [0, 0.5, 0], "radius": 0.5 }, "material": "m" },
               { "name": "floor", "shape": { "type": "plane", "size": 6 }, "material": "m" } ]
  SCENE_MOVE })";

std::string scene_text(const std::string& moves, const std::string& scene_move) {
  std::string s = kScene;
  s.replace(s.find("MOVES"), 5, moves);
  s.replace(s.find("SCENE_MOVE"), 10, scene_move);
  return s;
}

TEST(scene_moves, camera_moves_in_the_file_match_the_camera_methods) {
  const auto d = parse_scene_description(
      scene_text(
          R"(, "moves": [ { "turn_right": 10 }, { "turn_up": -5 }, { "roll": 3 }, { "move_forward": 1.5 } ])",
          ""),
      "m.json");
  Camera expected = make_camera(parse_scene_description(scene_text("", ""), "m.json").camera);
  constexpr double deg = 3.14159265358979323846 / 180.0;
  expected.turn_right(10 * deg);
  expected.turn_up(-5 * deg);
  expected.roll(3 * deg);
  expected.move(0, 0, 1.5);
  const Camera got = make_camera(d.camera);
  EXPECT_NEAR(glm::length(got.position - expected.position), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(got.forward - expected.forward), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(got.up - expected.up), 0.0, 1e-12);
  // And the moves survive saving.
  const std::string saved = scene_description_to_json(d);
  EXPECT_EQ(scene_description_to_json(parse_scene_description(saved, "m.json")), saved);
  EXPECT_NE(saved.find("\"turn_right\": 10"), std::string::npos);
}

TEST(scene_moves, scene_move_turns_objects_and_optionally_lights) {
  const auto still = build_scene(parse_scene_description(scene_text("", ""), "m.json"));
  const auto turned = build_scene(parse_scene_description(
      scene_text("",
                 R"(, "scene_move": { "transform": [ { "rotate_z": 90 } ], "move_lights": true })"),
      "m.json"));
  // A rotation by 90 degrees about OZ takes (x, y, z) to (-y, x, z).
  const Vec3 a = still.vertex(0, 0), b = turned.vertex(0, 0);
  EXPECT_NEAR(b.x, -a.y, 1e-12);
  EXPECT_NEAR(b.y, a.x, 1e-12);
  EXPECT_NEAR(turned.lights[0].position.x, -4.0, 1e-12);
  EXPECT_NEAR(turned.lights[0].direction.x, 1.0, 1e-12);
  const auto lights_stay = build_scene(parse_scene_description(
      scene_text("", R"(, "scene_move": { "transform": [ { "rotate_z": 90 } ] })"), "m.json"));
  EXPECT_EQ(lights_stay.lights[0].position, still.lights[0].position);
}

TEST(scene_moves, command_line_flags_equal_the_same_moves_in_the_file) {
  const std::string dir = test::output_dir("scene_moves_cli");
  std::ofstream(dir + "/plain.json") << scene_text("", "");
  std::ofstream(dir + "/moved.json") << scene_text(
      R"(, "moves": [ { "turn_right": 8 }, { "move_up": 0.3 } ])",
      R"(, "scene_move": { "transform": [ { "rotate_y": 30 } ], "move_lights": true })");
  const std::string raystep = test::bin_path("raystep");
  auto r = test::run_command(raystep + " render " + dir +
                             "/plain.json -q --stage shadows --turn-right 8 --move-up 0.3 "
                             "--rotate-y 30 --move-lights -o " +
                             dir + "/flags.exr --save-scene " + dir + "/saved.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(raystep + " render " + dir + "/moved.json -q --stage shadows -o " + dir +
                        "/file.exr");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_command(raystep + " render " + dir + "/saved.json -q --stage shadows -o " + dir +
                        "/saved.exr");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Image flags = read_image(dir + "/flags.exr"), file = read_image(dir + "/file.exr"),
              saved = read_image(dir + "/saved.exr");
  EXPECT_EQ(test::compare_images(flags, file, 1e-5, dir + "/flags-vs-file.png").pixels_over, 0);
  EXPECT_EQ(test::compare_images(flags, saved, 0.0, dir + "/flags-vs-saved.png").pixels_over, 0);
}

// apply_moves is the engine's (scene/moves.hpp), shared by the flags and the live mode's keys.
TEST(scene_moves, apply_moves_appends_the_object_steps_and_stores_the_moved_camera) {
  SceneDescription d = parse_scene_description(scene_text("", ""), "m.json");
  SceneMoves m;
  m.objects = {"ball"};
  m.rotate_y = 30;
  m.translate = {0, 1, 0};
  m.turn_right = 8;
  EXPECT_TRUE(m.moves_objects());
  EXPECT_TRUE(m.moves_camera());
  const Camera before = make_camera(d.camera);
  apply_moves(m, d);
  ASSERT_EQ(d.objects[0].transform.size(), 2u);
  EXPECT_EQ(d.objects[0].transform[0].kind, TransformStep::Kind::rotate_y);
  EXPECT_EQ(d.objects[0].transform[0].degrees, 30.0);
  EXPECT_EQ(d.objects[0].transform[1].kind, TransformStep::Kind::translate);
  EXPECT_TRUE(d.objects[1].transform.empty());  // the floor was not named
  EXPECT_FALSE(d.camera.look_at.has_value());
  Camera expected = before;
  expected.turn_right(8 * 3.14159265358979323846 / 180.0);
  ASSERT_TRUE(d.camera.direction.has_value());
  EXPECT_EQ(*d.camera.direction, expected.forward);
  EXPECT_EQ(d.camera.up, expected.up);
  EXPECT_FALSE(SceneMoves{}.moves_objects());
  EXPECT_FALSE(SceneMoves{}.moves_camera());
}

TEST(scene_moves, an_unknown_object_is_named_as_the_option_that_gave_it) {
  SceneDescription d = parse_scene_description(scene_text("", ""), "m.json");
  SceneMoves m;
  m.objects = {"ghost"};
  m.scale = 2;
  try {
    apply_moves(m, d);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "command line");
    EXPECT_EQ(e.place(), "--object");
    EXPECT_EQ(e.expected(), "the name of an object in the scene");
    EXPECT_EQ(e.found(), "\"ghost\"");
  }
  EXPECT_TRUE(d.objects[0].transform.empty());  // nothing moved
}

}  // namespace
}  // namespace raystep
