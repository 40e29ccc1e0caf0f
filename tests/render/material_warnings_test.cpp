// Materials whose kr/kt (or Part) the chosen transparency model ignores are warned about
// (render/material_warnings.hpp), once each, naming the file and the material's pointer.
#include "render/material_warnings.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "scene/scene_json.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

// A scene of one material on one or two spheres of the given refraction indices.
SceneDescription scene_with(const std::string& material, double index, double second_index = 0) {
  std::string objects = R"({ "name": "ball", "material": "m", "refraction_index": )" +
                        std::to_string(index) + R"(, "shape": { "type": "sphere" } })";
  if (second_index > 0) {
    objects += R"(, { "name": "lens", "material": "m", "refraction_index": )" +
               std::to_string(second_index) + R"(, "shape": { "type": "sphere" } })";
  }
  return parse_scene_description(R"({ "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "materials": [ { "name": "plain" }, )" +
                                     material + R"( ],
    "objects": [ )" + objects + " ] }",
                                 "mirror.json");
}

const std::string kMirror = R"({ "name": "m", "ka": 0, "kd": 0.1, "ks": 0.1, "kr": 0.8 })";
const std::string kGlassForRefraction = R"({ "name": "m", "ka": 0, "kd": 0.05, "ks": 0.15 })";

TEST(material_warnings, a_kr_mirror_on_clear_objects_renders_as_glass_under_refraction) {
  const auto w =
      material_warnings(scene_with(kMirror, 1.0), Stage::shadows, TransparencyModel::refraction);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("mirror.json: at /materials/1 (\"m\"): kr 0.8 is ignored", 0), 0u) << w[0];
  EXPECT_NE(w[0].find("clear glass"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("\"ball\""), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("\"refraction_index\" above 10000"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("--transparency simple"), std::string::npos) << w[0];
}

TEST(material_warnings, a_material_on_two_objects_is_warned_about_once) {
  const auto w = material_warnings(scene_with(kMirror, 1.0, 1.5), Stage::shadows,
                                   TransparencyModel::refraction);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("\"ball\" and \"lens\""), std::string::npos) << w[0];
}

TEST(material_warnings, a_mirror_written_for_both_models_is_not_warned_about) {
  for (const auto model : {TransparencyModel::refraction, TransparencyModel::simple}) {
    EXPECT_TRUE(material_warnings(scene_with(kMirror, 100000.0), Stage::shadows, model).empty());
  }
}

TEST(material_warnings, kr_without_room_for_part_renders_opaque_under_refraction) {
  // ka + kd + ks are the defaults (0.1 + 0.7 + 0.2 = 1): Part is 0, kr 0.5 makes no mirror.
  const auto w = material_warnings(scene_with(R"({ "name": "m", "kr": 0.5 })", 100000.0),
                                   Stage::shadows, TransparencyModel::refraction);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("renders opaque"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("ka + kd + ks = 0.5"), std::string::npos) << w[0];
}

TEST(material_warnings, transmission_on_a_metal_renders_as_a_mirror_under_refraction) {
  const auto w = material_warnings(
      scene_with(R"({ "name": "m", "ka": 0, "kd": 0.1, "ks": 0.1, "kt": 0.8 })", 100000.0),
      Stage::shadows, TransparencyModel::refraction);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("kt 0.8 is ignored"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("renders as a mirror"), std::string::npos) << w[0];
}

TEST(material_warnings, glass_written_for_refraction_renders_opaque_under_simple) {
  const SceneDescription s = scene_with(kGlassForRefraction, 1.5);
  EXPECT_TRUE(material_warnings(s, Stage::shadows, TransparencyModel::refraction).empty());
  const auto w = material_warnings(s, Stage::shadows, TransparencyModel::simple);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].rfind("mirror.json: at /materials/1 (\"m\"): Part = 1 - ka - kd - ks = 0.8", 0),
            0u)
      << w[0];
  EXPECT_NE(w[0].find("--transparency simple"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("\"kt\": 0.8"), std::string::npos) << w[0];
}

TEST(material_warnings, only_from_stage_refraction_on) {
  // At stage reflection a mirror is its own kr, whatever the model; before it, no rays at all.
  for (const Stage s : {Stage::primary, Stage::frames, Stage::reflection}) {
    EXPECT_TRUE(
        material_warnings(scene_with(kMirror, 1.0), s, TransparencyModel::refraction).empty());
  }
  for (const Stage s : {Stage::refraction, Stage::shading, Stage::hierarchies}) {
    EXPECT_EQ(material_warnings(scene_with(kMirror, 1.0), s, TransparencyModel::refraction).size(),
              1u);
  }
}

TEST(material_warnings, a_material_no_object_uses_is_not_looked_at) {
  const SceneDescription s = parse_scene_description(R"({ "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "materials": [ { "name": "plain" }, { "name": "unused", "kr": 0.5 } ],
    "objects": [ { "material": "plain", "shape": { "type": "sphere" } } ] })",
                                                     "unused.json");
  EXPECT_TRUE(material_warnings(s, Stage::shadows, TransparencyModel::refraction).empty());
}

TEST(material_warnings, a_checker_material_counts_as_used) {
  const SceneDescription s = parse_scene_description(R"({ "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "materials": [ { "name": "plain" }, { "name": "tiles", "kr": 0.5 } ],
    "objects": [ { "material": "plain",
                   "shape": { "type": "plane", "divisions": 2, "checker_material": "tiles" } } ] })",
                                                     "checker.json");
  const auto w = material_warnings(s, Stage::shadows, TransparencyModel::refraction);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("/materials/1"), std::string::npos) << w[0];
}

// The scenes and lessons the project ships are written for both models: no warning in either.
TEST(material_warnings, the_shipped_scenes_give_none) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(test::source_path("scenes")))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  for (const auto& e : std::filesystem::directory_iterator(test::source_path("lessons")))
    if (std::filesystem::exists(e.path() / "scene.json"))
      files.push_back((e.path() / "scene.json").string());
  ASSERT_GE(files.size(), 8u);
  for (const auto& f : files) {
    const SceneDescription s = load_scene_description(f);
    for (const auto model : {TransparencyModel::refraction, TransparencyModel::simple}) {
      const auto w = material_warnings(s, Stage::shadows, model);
      EXPECT_TRUE(w.empty()) << f << ": " << (w.empty() ? "" : w[0]);
    }
  }
}

}  // namespace
}  // namespace raystep
