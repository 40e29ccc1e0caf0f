// A wrong scene file must say where and what: the file, the place (a JSON pointer, or a line
// and column for a syntax error), what was expected and what was found (docs/scene-format.md).
// Each case below breaks one thing in an otherwise valid scene and checks all four parts, so a
// message that points at the wrong field, or says "found" nothing useful, fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

// A valid scene; each case replaces one unique piece of it.
const std::string kValid = R"({
  "format": "raystep-scene",
  "version": 1,
  "camera": { "position": [0, 1, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "width": 64, "height": 48 },
  "background": [0.5, 0.6, 0.7],
  "lights": [ { "type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "cone_degrees": 30 } ],
  "materials": [ { "name": "white", "color": [0.9, 0.9, 0.9], "ka": 0.1, "kd": 0.7, "ks": 0.2 },
                 { "name": "red", "color": [0.8, 0.1, 0.1] } ],
  "objects": [
    { "mesh": { "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]] },
      "material": "white", "refraction_index": 1.5 },
    { "shape": { "type": "sphere", "center": [0, 0, 0], "radius": 0.5 }, "material": "red" }
  ]
})";

std::string replace(const std::string& piece, const std::string& with) {
  const auto at = kValid.find(piece);
  EXPECT_NE(at, std::string::npos) << "the test's base scene has no " << piece;
  EXPECT_EQ(kValid.find(piece, at + 1), std::string::npos) << piece << " is not unique";
  std::string out = kValid;
  if (at != std::string::npos) out.replace(at, piece.size(), with);
  return out;
}

struct Expected {
  std::string place;     // exactly
  std::string expected;  // a part of InputError::expected()
  std::string found;     // a part of InputError::found()
};

// Parses `text` and checks every part of the error it must raise.
void expect_error(const std::string& text, const Expected& want) {
  try {
    parse_scene_description(text, "bad.json");
    ADD_FAILURE() << "no error for a scene expecting one at " << want.place;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.place(), want.place) << e.what();
    EXPECT_NE(e.expected().find(want.expected), std::string::npos)
        << "expected part \"" << e.expected() << "\" lacks \"" << want.expected << "\"";
    EXPECT_NE(e.found().find(want.found), std::string::npos)
        << "found part \"" << e.found() << "\" lacks \"" << want.found << "\"";
    // The one-line message the command line prints holds all of it, in this order.
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.json: at " + want.place + ": expected ", 0), 0u) << what;
  }
}

TEST(MalformedScene, TheBaseSceneIsValid) {
  // Otherwise every case below would test the wrong thing.
  std::vector<std::string> warnings;
  const SceneDescription d = parse_scene_description(kValid, "good.json", &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(d.objects.size(), 2u);
  EXPECT_NO_THROW(build_scene(d));
}

TEST(MalformedScene, SyntaxErrorGivesLineAndColumn) {
  // Line 3 lacks the colon: the parser stops at the 1 in column 13.
  const std::string text = "{\n  \"format\": \"raystep-scene\",\n  \"version\" 1,\n}";
  expect_error(text, {"line 3, column 13", "valid JSON", "syntax error"});
}

TEST(MalformedScene, SyntaxErrorAtTheEnd) {
  // A truncated file: the error is at the end, on the last line.
  const std::string text = kValid.substr(0, kValid.rfind(']'));
  const auto lines = std::count(text.begin(), text.end(), '\n') + 1;
  try {
    parse_scene_description(text, "bad.json");
    FAIL() << "a truncated file parsed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place().rfind("line " + std::to_string(lines) + ", column ", 0), 0u) << e.place();
    EXPECT_NE(e.found().find("end of input"), std::string::npos) << e.found();
  }
}

TEST(MalformedScene, WrongVersion) {
  expect_error(replace("\"version\": 1", "\"version\": 2"), {"/version", "version 1", "number 2"});
}

TEST(MalformedScene, NotASceneFormat) {
  expect_error(replace("\"raystep-scene\"", "\"other\""),
               {"/format", "\"raystep-scene\"", "string \"other\""});
}

TEST(MalformedScene, MissingCamera) {
  const std::string camera =
      R"("camera": { "position": [0, 1, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "width": 64, "height": 48 },)";
  expect_error(replace(camera, ""), {"/", "a member \"camera\"", "none"});
}

TEST(MalformedScene, WrongType) {
  expect_error(replace("\"width\": 64", "\"width\": \"wide\""),
               {"/camera/width", "a whole number", "string \"wide\""});
  expect_error(replace("\"width\": 64", "\"width\": 64.5"),
               {"/camera/width", "a whole number", "number 64.5"});
  expect_error(replace("\"position\": [0, 1, 5]", "\"position\": [0, 1]"),
               {"/camera/position", "an array of 3 numbers", "array of 2"});
}

TEST(MalformedScene, NegativeRadius) {
  expect_error(replace("\"radius\": 0.5", "\"radius\": -0.5"),
               {"/objects/1/shape/radius", "(0, ", "number -0.5"});
}

TEST(MalformedScene, ColorOutOfRange) {
  expect_error(replace("[0.8, 0.1, 0.1]", "[0.8, 1.1, 0.1]"),
               {"/materials/1/color/1", "[0, 1]", "number 1.1"});
  expect_error(replace("\"background\": [0.5, 0.6, 0.7]", "\"background\": [-0.5, 0.6, 0.7]"),
               {"/background/0", "[0, 1]", "number -0.5"});
}

TEST(MalformedScene, UnknownMaterialName) {
  expect_error(replace("\"material\": \"red\"", "\"material\": \"blue\""),
               {"/objects/1/material", "the name of a material in /materials", "\"blue\""});
}

TEST(MalformedScene, TriangleIndexOutOfRange) {
  expect_error(replace("[[0, 1, 2]]", "[[0, 1, 3]]"),
               {"/objects/0/mesh/triangles/0/2", "[0, 2]", "number 3"});
}

TEST(MalformedScene, ZeroUpVector) {
  expect_error(replace("\"up\": [0, 1, 0]", "\"up\": [0, 0, 0]"),
               {"/camera/up", "a non-zero vector", "[0,0,0]"});
}

TEST(MalformedScene, UpParallelToViewingDirection) {
  // Looking straight down with "up" also down: no image plane can be set up.
  expect_error(replace("\"look_at\": [0, 0, 0], \"up\": [0, 1, 0]",
                       "\"look_at\": [0, -3, 5], \"up\": [0, -2, 0]"),
               {"/camera/up", "not parallel to the viewing direction", "[0,-2,0]"});
}

TEST(MalformedScene, WidthAboveTheLimit) {
  expect_error(replace("\"width\": 64", "\"width\": 1000000000"),
               {"/camera/width", "16384", "number 1000000000"});
}

TEST(MalformedScene, LocalTermsAboveOne) {
  expect_error(replace("\"ks\": 0.2", "\"ks\": 0.5"),
               {"/materials/0", "ka + kd + ks <= 1", "ka + kd + ks = 1.3"});
}

TEST(MalformedScene, ReflectionPlusTransmissionAboveOne) {
  expect_error(replace("\"name\": \"red\",", "\"name\": \"red\", \"kr\": 0.6, \"kt\": 0.6,"),
               {"/materials/1", "kr + kt <= 1", "kr + kt = 1.2"});
}

TEST(MalformedScene, RefractionIndexNotPositive) {
  expect_error(replace("\"refraction_index\": 1.5", "\"refraction_index\": 0"),
               {"/objects/0/refraction_index", "(0, ", "number 0"});
  expect_error(replace("\"refraction_index\": 1.5", "\"refraction_index\": -1.3"),
               {"/objects/0/refraction_index", "(0, ", "number -1.3"});
}

// The first object, of refraction_index 1.5, given `dispersion` as its "dispersion" member.
std::string with_dispersion(const std::string& dispersion) {
  return replace("\"refraction_index\": 1.5",
                 "\"refraction_index\": 1.5, \"dispersion\": " + dispersion);
}

TEST(MalformedScene, DispersionWithANegativeAbbeNumber) {
  expect_error(with_dispersion("{ \"abbe\": -20 }"),
               {"/objects/0/dispersion/abbe", "(0, ", "number -20"});
  expect_error(with_dispersion("{ \"abbe\": 0 }"),
               {"/objects/0/dispersion/abbe", "(0, ", "number 0"});
  expect_error(with_dispersion("{ \"cauchy_b\": -0.01 }"),
               {"/objects/0/dispersion/cauchy_b", "[0, ", "number -0.01"});
  expect_error(with_dispersion("{ \"abbe\": \"20\" }"),
               {"/objects/0/dispersion/abbe", "a number", "string \"20\""});
}

TEST(MalformedScene, DispersionWithBothMembersOrNeither) {
  expect_error(with_dispersion("{ \"abbe\": 20, \"cauchy_b\": 0.01 }"),
               {"/objects/0/dispersion", "exactly one of \"abbe\" and \"cauchy_b\"",
                "object {\"abbe\":20,\"cauchy_b\":0.01}"});
  expect_error(with_dispersion("{}"),
               {"/objects/0/dispersion", "exactly one of \"abbe\" and \"cauchy_b\"", "object {}"});
  expect_error(with_dispersion("20"),
               {"/objects/0/dispersion", "an object with \"abbe\" or \"cauchy_b\"", "number 20"});
}

TEST(MalformedScene, DispersionThatLeavesTheRangeOfAnIndex) {
  // An Abbe number of 0.1 on n_d = 1.5 would take the index below 0 at the red end.
  expect_error(
      with_dispersion("{ \"abbe\": 0.1 }"),
      {"/objects/0/dispersion", "keeps the index in (0, 1e6] from 400 to 700 nm", "at 700 nm"});
  // A metal reflects only; a dispersion would be a glass's.
  expect_error(replace("\"refraction_index\": 1.5",
                       "\"refraction_index\": 100000, \"dispersion\": { \"abbe\": 30 }"),
               {"/objects/0/dispersion", "no dispersion on a metal", "refraction_index 100000"});
}

TEST(MalformedScene, SpotConeAbove90Degrees) {
  expect_error(replace("\"cone_degrees\": 30", "\"cone_degrees\": 120"),
               {"/lights/0/cone_degrees", "(0, 90]", "number 120"});
}

TEST(MalformedScene, SpotWithoutDirection) {
  expect_error(replace("\"direction\": [0, -1, 0], ", ""),
               {"/lights/0", "a member \"direction\"", "none"});
}

TEST(MalformedScene, DuplicateMaterialName) {
  expect_error(replace("\"name\": \"red\"", "\"name\": \"white\""),
               {"/materials/1/name", "a material name not used before", "\"white\""});
}

TEST(MalformedScene, BoxCornersInTheWrongOrder) {
  expect_error(replace(R"({ "type": "sphere", "center": [0, 0, 0], "radius": 0.5 })",
                       R"({ "type": "box", "min": [0, 0, 0], "max": [1, -1, 1] })"),
               {"/objects/1/shape/max", "a corner above \"min\"", "[1,-1,1]"});
}

TEST(MalformedScene, UnknownShapeType) {
  expect_error(replace("\"type\": \"sphere\"", "\"type\": \"torus\""),
               {"/objects/1/shape/type", "\"sphere\", \"box\", \"plane\" or \"cylinder\"",
                "string \"torus\""});
}

TEST(MalformedScene, MissingMeshFileIsReportedByBuild) {
  // Parsing only records the file name; building the scene opens it and must say which object
  // named it, and which file it looked for (relative to the scene's folder).
  const std::string folder = test::output_dir("MalformedScene.MissingMeshFile");
  const std::string path = folder + "/scene.json";
  std::ofstream(path) << replace(
      R"({ "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]] })",
      R"({ "file": "meshes/nowhere.obj" })");
  const SceneDescription d = load_scene_description(path);
  try {
    build_scene(d);
    FAIL() << "a missing mesh file was not reported";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.place(), "/objects/0/mesh/file") << e.what();
    EXPECT_NE(e.found().find(folder + "/meshes/nowhere.obj"), std::string::npos) << e.found();
    EXPECT_FALSE(e.expected().empty());
  }
}

TEST(MalformedScene, UnknownFieldsWarnAndNameThePointer) {
  // A misspelt field is not an error (files from newer versions still load), but it must not
  // pass silently: each gives a warning naming its place.
  std::string text = replace("\"width\": 64", "\"width\": 64, \"fov\": 40");
  const auto at = text.find("\"name\": \"red\"");
  text.replace(at, 13, "\"name\": \"red\", \"colour\": [1, 0, 0]");
  std::vector<std::string> warnings;
  const SceneDescription d = parse_scene_description(text, "typo.json", &warnings);
  EXPECT_EQ(d.camera.width, 64);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("typo.json"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("/camera/fov"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("/materials/1/colour"), std::string::npos) << warnings[1];
  // The misspelt "colour" was ignored: the colour written correctly stays.
  EXPECT_EQ(d.materials[1].material.color, Color(0.8, 0.1, 0.1));
}

}  // namespace
}  // namespace raystep
