// Scene files, format version 1 (docs/scene-format.md). Saving writes every field in a fixed
// order, so save(load(save(x))) == save(x) byte for byte: a scene saved by the inspector or by
// `render --save-scene` can be diffed, and loading it again changes nothing. And loading must
// read what the file says (spot checks on the lesson-1 scene).
#include "scene/scene_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "scene/build.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

using test::source_path;

constexpr double kDeg = std::numbers::pi / 180.0;

// save -> load -> save must be a fixed point; returns the first text for further checks.
std::string expect_round_trip(const SceneDescription& d) {
  const std::string first = scene_description_to_json(d);
  std::vector<std::string> warnings;
  const SceneDescription again = parse_scene_description(first, "saved.json", &warnings);
  const std::string second = scene_description_to_json(again);
  EXPECT_EQ(first, second);
  // What we write, we know: no "unknown field" warnings on our own output.
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  return first;
}

TEST(SceneJson, LessonSceneRoundTrips) {
  const SceneDescription d =
      load_scene_description(source_path("lessons/01-primary-rays/scene.json"));
  const std::string text = expect_round_trip(d);
  EXPECT_NE(text.find("\"format\": \"raystep-scene\""), std::string::npos);
  EXPECT_NE(text.find("\"version\": 1"), std::string::npos);
}

TEST(SceneJson, LessonSceneLoadsWhatTheFileSays) {
  std::vector<std::string> warnings;
  const std::string path = source_path("lessons/01-primary-rays/scene.json");
  const SceneDescription d = load_scene_description(path, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(d.file, path);

  EXPECT_EQ(d.camera.position, Vec3(0, 1.2, 4.5));
  ASSERT_TRUE(d.camera.look_at);
  EXPECT_EQ(*d.camera.look_at, Vec3(0, 0.6, 0));
  EXPECT_FALSE(d.camera.direction);
  EXPECT_EQ(d.camera.up, Vec3(0, 1, 0));
  EXPECT_EQ(d.camera.width, 320);
  EXPECT_EQ(d.camera.height, 240);
  EXPECT_EQ(d.background, Color(0.55, 0.7, 0.9));
  EXPECT_EQ(d.ambient, Color(0.2));

  ASSERT_EQ(d.lights.size(), 1u);
  EXPECT_EQ(d.lights[0].name, "key");
  EXPECT_EQ(d.lights[0].light.type, LightType::omni);
  EXPECT_EQ(d.lights[0].light.position, Vec3(3, 5, 4));

  ASSERT_EQ(d.materials.size(), 5u);
  EXPECT_EQ(d.materials[2].material.name, "red");
  EXPECT_EQ(d.materials[2].material.color, Color(0.85, 0.2, 0.15));
  // Fields the file leaves out take the documented defaults.
  EXPECT_EQ(d.materials[2].material.ka, 0.1);
  EXPECT_EQ(d.materials[2].material.kd, 0.7);
  EXPECT_EQ(d.materials[2].material.ks, 0.2);
  EXPECT_EQ(d.materials[2].material.kr, 0.0);
  EXPECT_TRUE(d.materials[2].material.smooth);
  EXPECT_TRUE(d.materials[2].texture.empty());

  ASSERT_EQ(d.objects.size(), 4u);
  const auto& floor = std::get<PlaneShape>(std::get<Shape>(d.objects[0].geometry));
  EXPECT_EQ(floor.size, 8.0);
  EXPECT_EQ(floor.divisions, 8);
  EXPECT_EQ(floor.checker_material, "floor-dark");
  EXPECT_EQ(d.objects[0].material, "floor-light");

  EXPECT_EQ(d.objects[1].name, "ball");
  const auto& ball = std::get<SphereShape>(std::get<Shape>(d.objects[1].geometry));
  EXPECT_EQ(ball.center, Vec3(-0.9, 0.6, 0));
  EXPECT_EQ(ball.radius, 0.6);
  EXPECT_EQ(ball.subdivisions, 2);
  EXPECT_EQ(d.objects[1].index(), 1.0);  // not given: 1

  const auto& crate = d.objects[2];
  const auto& box = std::get<BoxShape>(std::get<Shape>(crate.geometry));
  EXPECT_EQ(box.min, Vec3(0.3, 0, -0.6));
  EXPECT_EQ(box.max, Vec3(1.3, 1, 0.4));
  ASSERT_EQ(crate.transform.size(), 1u);
  EXPECT_EQ(crate.transform[0].kind, TransformStep::Kind::rotate_y);
  EXPECT_EQ(crate.transform[0].degrees, 25.0);

  const auto& post = std::get<CylinderShape>(std::get<Shape>(d.objects[3].geometry));
  EXPECT_EQ(post.segments, 24);
  EXPECT_TRUE(post.caps);  // default
  EXPECT_EQ(post.height, 0.8);
}

// Every kind of value the format has, with numbers that are not round in binary.
SceneDescription everything_scene() {
  SceneDescription d;
  d.camera.position = {0.1, 2.3, -4.7};
  d.camera.direction = Vec3{0.2, -0.3, 1.0};
  d.camera.up = {0, 1, 0.1};
  d.camera.screen_distance = 1.3;
  d.camera.screen_width = 0.7;
  d.camera.width = 123;
  d.camera.height = 77;
  d.background = {0.1, 0.2, 0.3};
  d.ambient = {0.05, 0.07, 0.11};

  LightDescription omni{"bulb", {}};
  omni.light.position = {1, 2, 3};
  omni.light.intensity = {0.9, 0.8, 0.7};
  LightDescription spot{"", {}};
  spot.light.type = LightType::spot;
  spot.light.position = {-1, 4, 0.5};
  // Unit already, and unchanged by normalising again (an oblique one is tested on its own below).
  spot.light.direction = {0.6, -0.8, 0.0};
  spot.light.cone = 33.3 * kDeg;
  LightDescription falloff{"soft", {}};
  falloff.light.type = LightType::spot_falloff;
  falloff.light.position = {2, 5, -1};
  falloff.light.direction = {0, -1, 0};
  falloff.light.cone = 70 * kDeg;
  d.lights = {omni, spot, falloff};

  MaterialDescription glass;
  glass.material.name = "glass";
  glass.material.color = {0.9, 0.95, 1.0};
  glass.material.ka = 0.05;
  glass.material.kd = 0.1;
  glass.material.ks = 0.3;
  glass.material.kr = 0.1;
  glass.material.kt = 0.8;
  glass.material.phong = 150;
  glass.material.smooth = false;
  MaterialDescription wood;
  wood.material.name = "wood";
  wood.texture = "textures/wood grain.png";  // named, not loaded: parsing does not read it
  MaterialDescription dark;
  dark.material.name = "dark";
  dark.material.color = {0.1, 0.1, 0.1};
  d.materials = {glass, wood, dark};

  ObjectDescription sphere;
  sphere.name = "lens";
  sphere.geometry = Shape{SphereShape{{0.5, 1, -2}, 0.33, 4}};
  sphere.material = "glass";
  sphere.refraction_index = 1.52;
  sphere.attenuation = 0.25;
  sphere.dispersion = DispersionDescription{DispersionDescription::Kind::abbe, 36.4};
  sphere.transform = {{TransformStep::Kind::scale, {1, 0.5, 2}, 0},
                      {TransformStep::Kind::rotate_x, {}, 12.5},
                      {TransformStep::Kind::rotate_y, {}, -45},
                      {TransformStep::Kind::rotate_z, {}, 370},
                      {TransformStep::Kind::translate, {0.1, -0.2, 0.3}, 0}};
  ObjectDescription box;
  box.geometry = Shape{BoxShape{{-1, -1, -1}, {1, 0.5, 2}}};
  box.material = "wood";
  box.smooth = true;
  PlaneShape plane;
  plane.center = {0, -1, 0};
  plane.size = 20;
  plane.divisions = 10;
  plane.checker_material = "dark";
  ObjectDescription floor;
  floor.name = "floor";
  floor.geometry = Shape{plane};
  floor.material = "wood";
  CylinderShape cyl;
  cyl.base = {2, -1, 0};
  cyl.radius = 0.25;
  cyl.height = 1.5;
  cyl.segments = 9;
  cyl.caps = false;
  ObjectDescription tube;
  tube.geometry = Shape{cyl};
  tube.material = "dark";
  tube.smooth = false;
  InlineMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1.1}};
  mesh.normals = {glm::normalize(Vec3{0, 0, 1}), glm::normalize(Vec3{0.1, 0, 1}),
                  glm::normalize(Vec3{0, 0.1, 1}), glm::normalize(Vec3{1, 1, 1})};
  mesh.uvs = {{0, 0}, {1, 0}, {0, 1}, {0.25, 0.75}};
  mesh.triangles = {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}};
  mesh.triangle_materials = {"glass", "dark", "glass"};
  ObjectDescription tetra;
  tetra.name = "inline";
  tetra.geometry = mesh;
  tetra.material = "glass";
  tetra.refraction_index = 1.7;
  tetra.dispersion = DispersionDescription{DispersionDescription::Kind::cauchy_b, 0.0123};
  ObjectDescription imported;
  imported.name = "bunny";
  imported.geometry = MeshFile{"meshes/bunny.obj"};
  imported.material = "dark";
  d.objects = {sphere, box, floor, tube, tetra, imported};
  return d;
}

TEST(SceneJson, EveryFeatureRoundTrips) {
  const std::string text = expect_round_trip(everything_scene());
  // And what was written is what was given: spot checks through a second load.
  const SceneDescription d = parse_scene_description(text, "saved.json");
  ASSERT_TRUE(d.camera.direction);
  EXPECT_FALSE(d.camera.look_at);
  EXPECT_EQ(*d.camera.direction, Vec3(0.2, -0.3, 1.0));
  EXPECT_EQ(d.camera.width, 123);
  EXPECT_EQ(d.camera.screen_distance, 1.3);

  ASSERT_EQ(d.lights.size(), 3u);
  EXPECT_EQ(d.lights[0].light.type, LightType::omni);
  EXPECT_EQ(d.lights[1].light.type, LightType::spot);
  EXPECT_EQ(d.lights[1].name, "");
  EXPECT_NEAR(d.lights[1].light.cone, 33.3 * kDeg, 1e-15);  // degrees in the file, radians inside
  EXPECT_EQ(d.lights[2].light.type, LightType::spot_falloff);
  EXPECT_NEAR(d.lights[2].light.cone, 70 * kDeg, 1e-15);
  EXPECT_NE(text.find("\"cone_degrees\": 70"), std::string::npos);

  ASSERT_EQ(d.materials.size(), 3u);
  EXPECT_EQ(d.materials[0].material.kt, 0.8);
  EXPECT_FALSE(d.materials[0].material.smooth);
  EXPECT_EQ(d.materials[1].texture, "textures/wood grain.png");

  ASSERT_EQ(d.objects.size(), 6u);
  const auto& lens = d.objects[0];
  EXPECT_EQ(lens.refraction_index, 1.52);
  EXPECT_EQ(lens.attenuation, 0.25);
  ASSERT_TRUE(lens.dispersion);
  EXPECT_EQ(lens.dispersion->kind, DispersionDescription::Kind::abbe);
  EXPECT_EQ(lens.dispersion->value, 36.4);
  ASSERT_TRUE(d.objects[4].dispersion);
  EXPECT_EQ(d.objects[4].dispersion->kind, DispersionDescription::Kind::cauchy_b);
  EXPECT_EQ(d.objects[4].dispersion->value, 0.0123);
  EXPECT_FALSE(d.objects[1].dispersion);
  EXPECT_EQ(text.find("\"dispersion\""), text.rfind("\"dispersion\"", text.find("\"inline\"")))
      << "only the two dispersive objects write the member";
  ASSERT_EQ(lens.transform.size(), 5u);
  EXPECT_EQ(lens.transform[0].kind, TransformStep::Kind::scale);
  EXPECT_EQ(lens.transform[0].value, Vec3(1, 0.5, 2));
  EXPECT_EQ(lens.transform[3].kind, TransformStep::Kind::rotate_z);
  EXPECT_EQ(lens.transform[3].degrees, 370.0);
  EXPECT_EQ(lens.transform[4].value, Vec3(0.1, -0.2, 0.3));
  EXPECT_EQ(std::get<SphereShape>(std::get<Shape>(lens.geometry)).subdivisions, 4);

  ASSERT_TRUE(d.objects[1].smooth);
  EXPECT_TRUE(*d.objects[1].smooth);
  EXPECT_EQ(std::get<PlaneShape>(std::get<Shape>(d.objects[2].geometry)).checker_material, "dark");
  EXPECT_FALSE(std::get<CylinderShape>(std::get<Shape>(d.objects[3].geometry)).caps);

  const auto& m = std::get<InlineMesh>(d.objects[4].geometry);
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[3], Vec3(0.3, 0.3, 1.1));
  ASSERT_EQ(m.normals.size(), 4u);
  EXPECT_NEAR(glm::length(m.normals[3] - glm::normalize(Vec3{1, 1, 1})), 0.0, 1e-15);
  ASSERT_EQ(m.uvs.size(), 4u);
  EXPECT_EQ(m.uvs[3], Vec2(0.25, 0.75));
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[2], (std::array<uint32_t, 3>{1, 2, 3}));
  EXPECT_EQ(m.triangle_materials, (std::vector<std::string>{"glass", "dark", "glass"}));

  EXPECT_EQ(std::get<MeshFile>(d.objects[5].geometry).path, "meshes/bunny.obj");
}

// The loader normalises spot directions and inline-mesh normals. A file's value is thus
// changed once, at the first load; it must not change again at every later load, or a scene
// saved and reloaded drifts and the byte-for-byte promise breaks. About a third of all unit
// vectors are not fixed points of normalisation in floating point (glm::normalize(n) != n),
// so this needs vectors written obliquely, as people write them.
TEST(SceneJson, NormalisedVectorsAreAFixedPointOfSaveAndLoad) {
  const std::string text = R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "lights": [ { "type": "spot", "position": [0, 4, 0], "direction": [0.3, -1, 0.1],
                  "cone_degrees": 30 } ],
    "materials": [ { "name": "m" } ],
    "objects": [ { "mesh": { "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                             "normals": [[0.3, -1, 0.1], [1, 2, 3.5], [0.2, 0.7, -0.4]],
                             "triangles": [[0, 1, 2]] }, "material": "m" } ]
  })";
  const SceneDescription d = parse_scene_description(text, "oblique.json");
  expect_round_trip(d);
  // Whether the loader or the scene builder normalises, the tracer gets unit vectors.
  const Scene scene = build_scene(d);
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_NEAR(glm::length(scene.lights[0].direction), 1.0, 1e-15);
  EXPECT_NEAR(glm::length(scene.lights[0].direction - glm::normalize(Vec3{0.3, -1, 0.1})), 0.0,
              1e-15);
  ASSERT_EQ(scene.vertices.size(), 3u);
  for (const auto& v : scene.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0, 1e-15);
}

// A scale written as a single number is read as three equal factors and saved as three.
TEST(SceneJson, UniformScaleIsSavedAsThreeFactors) {
  const std::string text = R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "materials": [ { "name": "m" } ],
    "objects": [ { "shape": { "type": "sphere" }, "material": "m", "transform": [ { "scale": 2 } ] } ]
  })";
  const SceneDescription d = parse_scene_description(text, "inline.json");
  ASSERT_EQ(d.objects[0].transform.size(), 1u);
  EXPECT_EQ(d.objects[0].transform[0].value, Vec3(2.0));
  // Defaults of a sphere, and of a camera that gave no size.
  const auto& s = std::get<SphereShape>(std::get<Shape>(d.objects[0].geometry));
  EXPECT_EQ(s.radius, 1.0);
  EXPECT_EQ(s.subdivisions, 3);
  EXPECT_EQ(d.camera.width, 320);
  EXPECT_EQ(d.camera.height, 240);
  expect_round_trip(d);
}

// An object's "dispersion" (docs/scene-format.md): an Abbe number or Cauchy's B, anchored at its
// refraction_index; the built object carries n(lambda), and one without the member has the plain
// index at every wavelength.
TEST(SceneJson, DispersionIsReadBuiltAndSavedBack) {
  const std::string text = R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "materials": [ { "name": "m" } ],
    "objects": [
      { "name": "flint", "shape": { "type": "sphere" }, "material": "m",
        "refraction_index": 1.62, "dispersion": { "abbe": 36 } },
      { "name": "cauchy", "shape": { "type": "sphere" }, "material": "m",
        "refraction_index": 1.5, "dispersion": { "cauchy_b": 0.0042 } },
      { "name": "plain", "shape": { "type": "sphere" }, "material": "m", "refraction_index": 1.33 },
      { "name": "zero", "shape": { "type": "sphere" }, "material": "m", "refraction_index": 1.4,
        "dispersion": { "cauchy_b": 0 } }
    ]
  })";
  std::vector<std::string> warnings;
  const SceneDescription d = parse_scene_description(text, "prism.json", &warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(d.objects.size(), 4u);
  ASSERT_TRUE(d.objects[0].dispersion);
  EXPECT_EQ(d.objects[0].dispersion->kind, DispersionDescription::Kind::abbe);
  EXPECT_EQ(d.objects[0].dispersion->value, 36.0);
  ASSERT_TRUE(d.objects[1].dispersion);
  EXPECT_EQ(d.objects[1].dispersion->kind, DispersionDescription::Kind::cauchy_b);
  EXPECT_EQ(d.objects[1].dispersion->value, 0.0042);
  EXPECT_FALSE(d.objects[2].dispersion);

  const Scene scene = build_scene(d);
  ASSERT_EQ(scene.objects.size(), 4u);
  const Object& flint = scene.objects[0];
  EXPECT_TRUE(flint.dispersion.dispersive());
  EXPECT_NEAR(flint.dispersion.index_at(kFraunhoferD), 1.62, 1e-14);
  EXPECT_NEAR(flint.index_at(kFraunhoferF) - flint.index_at(kFraunhoferC), 0.62 / 36.0, 1e-14);
  EXPECT_EQ(scene.objects[1].dispersion.b, 0.0042);
  EXPECT_NEAR(scene.objects[1].dispersion.index_at(kFraunhoferD), 1.5, 1e-14);
  for (const Object* o : {&scene.objects[2], &scene.objects[3]}) {
    EXPECT_FALSE(o->dispersion.dispersive()) << o->name;
    EXPECT_EQ(o->dispersion.a, o->refraction_index) << o->name;
    for (const auto& s : wavelength_samples()) {
      EXPECT_EQ(o->dispersion.index_at(s.nm), o->refraction_index);
      EXPECT_EQ(o->index_at(s.nm), o->refraction_index);
    }
  }
  // Written back as it was written, and only where it was written.
  const std::string saved = expect_round_trip(d);
  EXPECT_NE(saved.find("\"dispersion\": {\n        \"abbe\": 36.0\n"), std::string::npos) << saved;
  EXPECT_NE(saved.find("\"dispersion\": {\n        \"cauchy_b\": 0.0042\n"), std::string::npos);
  EXPECT_NE(saved.find("\"dispersion\": {\n        \"cauchy_b\": 0.0\n"), std::string::npos);
  const auto plain = saved.find("\"plain\""), zero = saved.find("\"zero\"");
  EXPECT_EQ(saved.substr(plain, zero - plain).find("dispersion"), std::string::npos);
}

TEST(SceneJson, AnUnknownMemberOfADispersionWarns) {
  const std::string text = R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
    "materials": [ { "name": "m" } ],
    "objects": [ { "shape": { "type": "sphere" }, "material": "m", "refraction_index": 1.5,
                   "dispersion": { "abbe": 40, "nd": 1.5 } } ]
  })";
  std::vector<std::string> warnings;
  const SceneDescription d = parse_scene_description(text, "typo.json", &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("/objects/0/dispersion/nd"), std::string::npos) << warnings[0];
  ASSERT_TRUE(d.objects[0].dispersion);
  EXPECT_EQ(d.objects[0].dispersion->value, 40.0);
}

}  // namespace
}  // namespace raystep
