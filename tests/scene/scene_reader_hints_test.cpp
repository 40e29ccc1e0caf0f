// The scene reader's help with near misses: a light type that is none suggests the one meant
// (another program's "point" is our "omni"), and "$schema" is accepted without a warning.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "scene/scene_json.hpp"

namespace raystep {
namespace {

std::string scene_with_light(const std::string& type) {
  return R"({ "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "lights": [ { "type": ")" +
         type + R"(", "position": [3, 3, 3] } ],
    "materials": [ { "name": "m" } ],
    "objects": [ { "material": "m", "shape": { "type": "sphere" } } ] })";
}

// The message of the error the scene with this light type gives ("" if none).
std::string light_error(const std::string& type) {
  try {
    parse_scene_description(scene_with_light(type), "lights.json");
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "/lights/0/type") << e.what();
    return e.what();
  }
  return "";
}

TEST(scene_reader_hints, a_light_type_that_is_none_suggests_the_one_meant) {
  const std::string expected = "expected \"omni\", \"spot\" or \"spot_falloff\"";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"point", "omni"},
      {"Point", "omni"},
      {"pointlight", "omni"},
      {"pont", "omni"},
      {"omin", "omni"},
      {"spto", "spot"},
      {"spotlight", "spot"},
      {"spot-falloff", "spot_falloff"},
      {"spot_fallof", "spot_falloff"},
  };
  for (const auto& [written, meant] : cases) {
    const std::string message = light_error(written);
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_NE(message.find("found string \"" + written + "\"; did you mean \"" + meant + "\"?"),
              std::string::npos)
        << message;
  }
}

TEST(scene_reader_hints, a_light_type_far_from_every_name_suggests_nothing) {
  for (const std::string written : {"area", "sun", "directional", ""}) {
    const std::string message = light_error(written);
    EXPECT_NE(message.find("found string \"" + written + "\""), std::string::npos) << message;
    EXPECT_EQ(message.find("did you mean"), std::string::npos) << message;
  }
  EXPECT_EQ(light_error("omni"), "");
}

TEST(scene_reader_hints, schema_is_accepted_without_a_warning) {
  std::vector<std::string> warnings;
  const std::string text = R"({ "$schema": "../docs/scene.schema.json",
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "materials": [ { "name": "m" } ],
    "objects": [ { "material": "m", "shape": { "type": "sphere" } } ], "$shcema": 1 })";
  parse_scene_description(text, "schema.json", &warnings);
  // Only the misspelt one is unknown.
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("unknown field \"$shcema\""), std::string::npos) << warnings[0];
}

}  // namespace
}  // namespace raystep
