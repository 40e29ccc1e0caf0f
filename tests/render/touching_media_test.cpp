// Objects that touch are one interface (engine/render/interface.hpp): glass against water, a
// liquid filling a glass, a bubble against its container's wall. Each case is followed ray by
// ray through the recorded tree and checked against Snell's law with the indices of the two
// media, not the indices of either medium against air.
#include <gtest/gtest.h>

#include <cmath>

#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "scene/build.hpp"
#include "scene/shapes.hpp"
#include "support/trace_sample.hpp"
#include "trace/ray_tree.hpp"

namespace raystep {
namespace {

constexpr double kGlass = 1.5, kWater = 1.33;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

// A surface that is all Part (Ka = Kd = Ks = 0): every ray splits by Fresnel alone.
MaterialDescription clear_material(const std::string& name) {
  MaterialDescription m;
  m.material.name = name;
  m.material.ka = m.material.kd = m.material.ks = 0.0;
  m.material.color = Color(1.0);
  m.material.smooth = false;
  return m;
}

// A box from its own 12 triangles; `inward` turns every face round, for the inside wall of a
// hollow container.
InlineMesh box_triangles(const Vec3& lo, const Vec3& hi, bool inward) {
  BoxShape b;
  b.min = lo;
  b.max = hi;
  const Mesh m = make_box(b);
  InlineMesh out;
  for (const Vertex& v : m.vertices) out.vertices.push_back(v.position);
  for (auto t : m.triangles) {
    if (inward) std::swap(t[1], t[2]);
    out.triangles.push_back(t);
  }
  return out;
}

ObjectDescription object(const std::string& name, InlineMesh geometry, double index,
                         double attenuation = 0.0) {
  ObjectDescription o;
  o.name = name;
  o.geometry = std::move(geometry);
  o.material = "clear";
  o.refraction_index = index;
  o.attenuation = attenuation;
  return o;
}

// Appends the faces of `more` to `mesh`: one object made of two closed surfaces.
void append(InlineMesh& mesh, const InlineMesh& more) {
  const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), more.vertices.begin(), more.vertices.end());
  for (auto t : more.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

Scene make_scene(std::vector<ObjectDescription> objects) {
  SceneDescription d;
  d.background = Color(0.2, 0.4, 0.6);
  d.ambient = Color(0.0);
  d.materials = {clear_material("clear")};
  d.objects = std::move(objects);
  return build_scene(d);
}

// Glass in x in [-1, 0], water in x in [0, 1]: they share the face x = 0.
Scene glass_against_water() {
  return make_scene({object("glass", box_triangles({-1, -1, -1}, {0, 1, 1}, false), kGlass),
                     object("water", box_triangles({0, -1, -1}, {1, 1, 1}, false), kWater)});
}

// One ray from `from` along `direction`, recorded.
RayTree trace_one(Scene scene, const Vec3& from, const Vec3& direction,
                  Stage stage = Stage::refraction) {
  scene.camera.position = from;
  scene.camera.forward = glm::normalize(direction);
  scene.camera.up = std::abs(scene.camera.forward.z) < 0.9 ? Vec3(0, 0, 1) : Vec3(0, 1, 0);
  scene.camera.up = glm::normalize(
      scene.camera.up - glm::dot(scene.camera.up, scene.camera.forward) * scene.camera.forward);
  scene.camera.width = scene.camera.height = 1;
  RenderOptions options;
  options.stage = stage;
  options.depth = 12;
  options.accel = AccelKind::bvh;
  return test::trace_sample(scene, options, 0.5, 0.5);
}

// The refracted child of a ray, or null.
const RayNode* refracted_child(const RayTree& tree, const RayNode& n) {
  for (int c : n.children)
    if (tree.rays[c].start.kind == RayKind::refracted) return &tree.rays[c];
  return nullptr;
}

// The angle between a direction and the normal of the planes x = const.
double angle_to_x(const Vec3& d) { return std::acos(std::abs(glm::normalize(d).x)); }

// In the xy plane, `degrees` off +x.
Vec3 towards_plus_x(double degrees) {
  return {std::cos(degrees * kDegree), std::sin(degrees * kDegree), 0.0};
}

TEST(touching_media, glass_to_water_bends_by_the_ratio_of_the_two_indices) {
  // From inside the glass (a back face tells the ray it was in the glass) at 30 degrees.
  const RayTree tree = trace_one(glass_against_water(), {-0.5, 0, 0}, towards_plus_x(30));
  const RayNode& root = tree.root();
  ASSERT_TRUE(root.surface);
  EXPECT_DOUBLE_EQ(root.surface->index_incident, kGlass);
  EXPECT_DOUBLE_EQ(root.surface->index_beyond, kWater);
  ASSERT_EQ(root.surface->crossed.size(), 2u);  // the glass's face and the water's
  EXPECT_NE(root.surface->crossed[0].object, root.surface->crossed[1].object);
  EXPECT_NE(root.surface->crossed[0].front_face, root.surface->crossed[1].front_face);
  // The face shown is the one the ray enters: the water's.
  EXPECT_EQ(root.surface->object, 1u);
  EXPECT_TRUE(root.surface->front_face);
  const RayNode* in_water = refracted_child(tree, root);
  ASSERT_NE(in_water, nullptr);
  EXPECT_NEAR(std::sin(angle_to_x(in_water->start.ray.direction)),
              kGlass * std::sin(30 * kDegree) / kWater, 1e-9);
  // It then leaves the water into air, 1.33 -> 1.
  ASSERT_TRUE(in_water->surface);
  EXPECT_DOUBLE_EQ(in_water->surface->index_incident, kWater);
  EXPECT_DOUBLE_EQ(in_water->surface->index_beyond, 1.0);
}

TEST(touching_media, the_critical_angle_from_glass_into_water_is_62_5_degrees) {
  const double critical = std::asin(kWater / kGlass) / kDegree;  // 62.46
  EXPECT_NEAR(critical, 62.46, 0.01);
  for (const double off : {-0.5, 0.5}) {
    const RayTree tree =
        trace_one(glass_against_water(), {-0.5, 0, 0}, towards_plus_x(critical + off));
    ASSERT_TRUE(tree.root().secondary);
    const bool reflected_whole = tree.root().secondary->total_internal_reflection;
    EXPECT_EQ(reflected_whole, off > 0) << critical + off << " degrees";
    // Against air the critical angle would be 41.8 degrees: both would be reflected whole.
    if (off < 0) {
      ASSERT_NE(refracted_child(tree, tree.root()), nullptr);
      EXPECT_GT(tree.root().secondary->kt, 0.0);
    }
  }
}

TEST(touching_media, air_to_water_to_glass_to_air_bends_at_each_interface_and_comes_out_parallel) {
  const Vec3 in = glm::normalize(Vec3(-std::cos(40 * kDegree), -std::sin(40 * kDegree), 0.0));
  const RayTree tree = trace_one(glass_against_water(), {2.0, 1.5, 0.0}, in);
  std::vector<std::pair<double, double>> media;
  std::vector<size_t> crossed;
  const RayNode* n = &tree.root();
  std::vector<double> sines;
  while (n && n->surface) {
    media.emplace_back(n->surface->index_incident, n->surface->index_beyond);
    crossed.push_back(n->surface->crossed.size());
    sines.push_back(std::sin(angle_to_x(n->start.ray.direction)));
    n = refracted_child(tree, *n);
  }
  ASSERT_NE(n, nullptr);
  sines.push_back(std::sin(angle_to_x(n->start.ray.direction)));
  ASSERT_EQ(media.size(), 3u);
  EXPECT_EQ(media[0], std::make_pair(1.0, kWater));
  EXPECT_EQ(media[1], std::make_pair(kWater, kGlass));
  EXPECT_EQ(media[2], std::make_pair(kGlass, 1.0));
  EXPECT_EQ(crossed, (std::vector<size_t>{1, 2, 1}));
  // Snell at each: n sin(theta) is the same in every medium.
  EXPECT_NEAR(sines[1] * kWater, sines[0], 1e-9);
  EXPECT_NEAR(sines[2] * kGlass, sines[0], 1e-9);
  EXPECT_NEAR(sines[3], sines[0], 1e-9);
  EXPECT_FALSE(n->result.hit);  // out into the sky
}

TEST(touching_media, a_liquid_filling_a_glass_meets_the_glass_not_the_air) {
  // A hollow glass block: its outer wall and its inner wall (faces turned inwards) are one
  // object. The liquid fills the inside and touches the inner wall everywhere; it absorbs, so
  // a ray that believed itself still in the liquid after leaving would come out darkened.
  InlineMesh container = box_triangles({-1, -1, -1}, {1, 1, 1}, false);
  append(container, box_triangles({-0.8, -0.8, -0.8}, {0.8, 0.8, 0.8}, true));
  const Scene scene = make_scene(
      {object("glass", container, kGlass),
       object("liquid", box_triangles({-0.8, -0.8, -0.8}, {0.8, 0.8, 0.8}, false), kWater, 0.5)});
  const Vec3 in = glm::normalize(Vec3(-1.0, -0.3, 0.1));
  const RayTree tree = trace_one(scene, {3.0, 0.5, 0.0}, in);
  std::vector<std::pair<double, double>> media;
  const RayNode* n = &tree.root();
  while (n && n->surface) {
    media.emplace_back(n->surface->index_incident, n->surface->index_beyond);
    n = refracted_child(tree, *n);
  }
  ASSERT_NE(n, nullptr);
  const std::vector<std::pair<double, double>> expected = {
      {1.0, kGlass}, {kGlass, kWater}, {kWater, kGlass}, {kGlass, 1.0}};
  EXPECT_EQ(media, expected);
  EXPECT_FALSE(n->result.hit);
  EXPECT_EQ(n->result.attenuation, 1.0);  // in air again: nothing absorbs
  // Only the crossing of the liquid is attenuated: the ray between the two inner walls.
  int attenuated = 0;
  for (const RayNode& r : tree.rays)
    if (r.start.kind == RayKind::refracted && r.result.attenuation < 1.0) ++attenuated;
  EXPECT_GE(attenuated, 1);
}

TEST(touching_media, a_bubble_against_the_wall_opens_straight_into_air) {
  // An air bubble inside a glass block, touching its wall x = 1 from inside. A ray entering
  // the block where the bubble touches passes from air to air: no bending, no reflection.
  const Scene scene =
      make_scene({object("glass", box_triangles({-1, -1, -1}, {1, 1, 1}, false), kGlass),
                  object("bubble", box_triangles({0.4, -0.3, -0.3}, {1, 0.3, 0.3}, false), 1.0)});
  const Vec3 in = glm::normalize(Vec3(-1.0, -0.2, 0.0));
  const RayTree tree = trace_one(scene, {2.0, 0.2, 0.0}, in);
  const RayNode& root = tree.root();
  ASSERT_TRUE(root.surface);
  EXPECT_EQ(root.surface->crossed.size(), 2u);
  EXPECT_DOUBLE_EQ(root.surface->index_incident, 1.0);
  EXPECT_DOUBLE_EQ(root.surface->index_beyond, 1.0);  // the bubble, not the glass around it
  ASSERT_TRUE(root.secondary);
  ASSERT_TRUE(root.secondary->fresnel);
  EXPECT_NEAR(*root.secondary->fresnel, 0.0, 1e-12);
  const RayNode* inside = refracted_child(tree, root);
  ASSERT_NE(inside, nullptr);
  EXPECT_NEAR(glm::length(inside->start.ray.direction - in), 0.0, 1e-12);
  // At the bubble's far face it leaves the bubble into the glass: 1 -> 1.5.
  ASSERT_TRUE(inside->surface);
  EXPECT_DOUBLE_EQ(inside->surface->index_incident, 1.0);
  EXPECT_DOUBLE_EQ(inside->surface->index_beyond, kGlass);
}

TEST(touching_media, a_ray_along_the_shared_face_enters_both_and_leaves_both) {
  // In the plane x = 0 itself, the shared face: the ray meets the edge where the two blocks'
  // faces z = 1 meet, enters both at once, runs inside the shared face, and leaves both at once
  // at z = -1, into air again, unbent (normal incidence) and with nothing left on its stack.
  const RayTree tree = trace_one(glass_against_water(), {0.0, 0.0, 3.0}, {0.0, 0.0, -1.0});
  for (const RayNode& n : tree.rays)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(n.result.color[k]));
  const RayNode& root = tree.root();
  ASSERT_TRUE(root.surface);
  EXPECT_EQ(root.surface->crossed.size(), 2u);
  EXPECT_DOUBLE_EQ(root.surface->index_incident, 1.0);
  const RayNode* inside = refracted_child(tree, root);
  ASSERT_NE(inside, nullptr);
  ASSERT_TRUE(inside->surface);
  EXPECT_EQ(inside->surface->crossed.size(), 2u);
  EXPECT_DOUBLE_EQ(inside->surface->index_beyond, 1.0);
  const RayNode* out = refracted_child(tree, *inside);
  ASSERT_NE(out, nullptr);
  EXPECT_NEAR(glm::length(out->start.ray.direction - Vec3(0, 0, -1)), 0.0, 1e-12);
  EXPECT_FALSE(out->result.hit);
}

TEST(touching_media, an_open_sheet_seen_from_behind_is_left_like_the_glass_it_closes) {
  // One square of glass facing +z, seen from -z: a back face, so the ray was inside that glass
  // (render/interface.hpp, media_before): n1 = 1.5, and it leaves into air.
  InlineMesh sheet;
  sheet.vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  const RayTree tree =
      trace_one(make_scene({object("sheet", sheet, kGlass)}), {0.1, 0.2, -2.0}, {0, 0, 1});
  ASSERT_TRUE(tree.root().surface);
  EXPECT_FALSE(tree.root().surface->front_face);
  EXPECT_DOUBLE_EQ(tree.root().surface->index_incident, kGlass);
  EXPECT_DOUBLE_EQ(tree.root().surface->index_beyond, 1.0);
}

}  // namespace
}  // namespace raystep
