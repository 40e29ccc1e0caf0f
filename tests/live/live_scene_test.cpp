// The live mode's scene (live/live_scene.hpp): presses of the original's keys move the scene as
// the command line's flags do, bit for bit; each change rebuilds only what it needs; a saved
// live scene renders the same image again.
#include "live/live_scene.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/error.hpp"
#include "live/live_steps.hpp"
#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/moves.hpp"
#include "scene/scene_json.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

bool have_bunny() { return std::filesystem::exists("/usr/share/glmark2/models/bunny.obj"); }

SceneDescription small_showcase_description() {
  SceneDescription d = load_scene_description(test::source_path("scenes/showcase.json"));
  d.camera.width = 64;
  d.camera.height = 48;
  return d;
}

RenderOptions two_threads() {
  RenderOptions o;
  o.threads = 2;
  return o;
}

Image render_live(const LiveScene& live) {
  return render_image(live.scene(), live.accelerator(), live.options(), live.textures());
}

// What `raystep render` does with a description: build, accelerator, sampler, render.
Image render_fresh(const SceneDescription& d, const RenderOptions& o) {
  const Scene scene = build_scene(d);
  const auto accel = make_accelerator(scene, o);
  const TextureSampler textures(scene, o.texture_filter);
  return render_image(scene, *accel, o, textures);
}

class live_scene : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have_bunny()) GTEST_SKIP() << "the showcase's bunny (glmark2-data) is not installed";
  }
};

TEST_F(live_scene, camera_presses_equal_the_summed_flags_and_rebuild_no_accelerator) {
  LiveScene live(small_showcase_description(), two_threads());
  live.prepare();
  const LiveSteps steps = LiveSteps::for_scene(live.scene());
  for (int i = 0; i < 3; ++i) live.move(step_moves(LiveMove::turn_right, +1, steps));
  for (int i = 0; i < 2; ++i) live.move(step_moves(LiveMove::move_forward, +1, steps));
  live.move(step_moves(LiveMove::turn_up, -1, steps));
  live.prepare();
  EXPECT_EQ(live.builds().scenes, 1);
  EXPECT_EQ(live.builds().accelerators, 1);
  EXPECT_EQ(live.builds().samplers, 1);

  // The command line: --turn-right 15, then (on the saved scene) --move-forward 2 steps, then
  // --turn-up -5, each one apply_moves on a freshly loaded description.
  SceneDescription d = small_showcase_description();
  SceneMoves turn, forward, down;
  turn.turn_right = steps.degrees + steps.degrees + steps.degrees;
  forward.move_forward = steps.distance + steps.distance;
  down.turn_up = -steps.degrees;
  apply_moves(turn, d);
  apply_moves(forward, d);
  apply_moves(down, d);
  EXPECT_EQ(live.description().camera.position, d.camera.position);
  EXPECT_EQ(live.description().camera.direction, d.camera.direction);
  EXPECT_EQ(live.description().camera.up, d.camera.up);
  EXPECT_EQ(test::count_different(render_live(live), render_fresh(d, live.options())), 0);
}

TEST_F(live_scene, object_presses_are_one_transform_step_and_refit_the_bvh) {
  LiveScene live(small_showcase_description(), two_threads());
  live.prepare();
  LiveSteps steps = LiveSteps::for_scene(live.scene());
  SceneMoves press = step_moves(LiveMove::rotate_y, +1, steps);
  press.objects = {"bunny"};
  for (int i = 0; i < 4; ++i) live.move(press);
  SceneMoves up = step_moves(LiveMove::translate_y, +1, steps);
  up.objects = {"bunny"};
  live.move(up);
  live.prepare();
  EXPECT_EQ(live.builds().scenes, 2);
  // The same triangles moved: the BVH is refitted, not built again.
  EXPECT_EQ(live.builds().accelerators, 1);
  EXPECT_EQ(live.builds().refits, 1);
  EXPECT_EQ(live.builds().samplers, 1);  // the same textures: the pyramids are kept

  const auto& bunny = live.description().objects[1];
  ASSERT_EQ(bunny.name, "bunny");
  const SceneDescription original = small_showcase_description();
  ASSERT_EQ(bunny.transform.size(), original.objects[1].transform.size() + 2);
  EXPECT_EQ(bunny.transform[bunny.transform.size() - 2].degrees, 20.0);

  SceneDescription d = original;
  SceneMoves turn, lift;
  turn.objects = lift.objects = {"bunny"};
  turn.rotate_y = 20;
  lift.translate = {0, steps.distance, 0};
  apply_moves(turn, d);
  apply_moves(lift, d);
  EXPECT_EQ(test::count_different(render_live(live), render_fresh(d, live.options())), 0);
}

TEST_F(live_scene, a_light_edit_changes_the_image_and_rebuilds_nothing) {
  LiveScene live(small_showcase_description(), two_threads());
  live.prepare();
  const Image before = render_live(live);
  live.description().lights[0].light.intensity = Color(0.3);
  live.changed(LiveScene::Change::lights);
  live.prepare();
  EXPECT_EQ(live.builds().scenes, 1);
  EXPECT_EQ(live.builds().accelerators, 1);
  EXPECT_EQ(live.scene().lights[0].intensity, Color(0.3));
  const Image after = render_live(live);
  EXPECT_GT(test::count_different(before, after), 64 * 48 / 4);
  EXPECT_EQ(test::count_different(after, render_fresh(live.description(), live.options())), 0);
}

TEST_F(live_scene, lights_are_added_at_the_origin_with_intensity_one_and_deleted) {
  LiveScene live(small_showcase_description(), two_threads());
  live.prepare();
  const size_t lights = live.scene().lights.size();
  const int added = live.add_light();
  EXPECT_EQ(added, int(lights));
  live.prepare();
  ASSERT_EQ(live.scene().lights.size(), lights + 1);
  const Light& l = live.scene().lights.back();
  EXPECT_EQ(l.type, LightType::omni);
  EXPECT_EQ(l.position, Vec3(0.0));
  EXPECT_EQ(l.intensity, Color(1.0));
  EXPECT_FALSE(live.description().lights.back().name.empty());
  live.delete_light(0);
  live.prepare();
  EXPECT_EQ(live.scene().lights.size(), lights);
  EXPECT_EQ(live.scene().lights.back().position, Vec3(0.0));
  EXPECT_THROW(live.delete_light(int(lights)), std::out_of_range);
  EXPECT_EQ(live.builds().accelerators, 1);
}

TEST_F(live_scene, an_options_change_rebuilds_only_for_another_accelerator_or_filter) {
  LiveScene live(small_showcase_description(), two_threads());
  live.prepare();
  live.options().stage = Stage::shading;  // still the BVH
  live.options().antialias = true;
  live.options().depth = 3;
  live.changed(LiveScene::Change::options);
  live.prepare();
  EXPECT_EQ(live.builds().accelerators, 1);
  EXPECT_EQ(live.builds().samplers, 1);
  live.options().stage = Stage::hierarchies;  // the sphere tree
  live.changed(LiveScene::Change::options);
  live.prepare();
  EXPECT_EQ(live.builds().accelerators, 2);
  EXPECT_EQ(live.accelerator().name(), make_accelerator(live.scene(), live.options())->name());
  live.options().sphere_tree_nearest_first = false;  // the same kind, built another way
  live.changed(LiveScene::Change::options);
  live.prepare();
  EXPECT_EQ(live.builds().accelerators, 3);
  live.options().texture_filter = TextureFilter::nearest;
  live.changed(LiveScene::Change::options);
  live.prepare();
  EXPECT_EQ(live.builds().accelerators, 3);
  EXPECT_EQ(live.builds().samplers, 2);
  EXPECT_EQ(live.textures().filter(), TextureFilter::nearest);
  EXPECT_EQ(live.builds().scenes, 1);
}

TEST_F(live_scene, the_saved_scene_renders_the_same_image) {
  LiveScene live(small_showcase_description(), two_threads());
  live.prepare();
  const LiveSteps steps = LiveSteps::for_scene(live.scene());
  live.move(step_moves(LiveMove::turn_right, -1, steps));
  SceneMoves grow = step_moves(LiveMove::scale, +1, steps);
  grow.objects = {"crate"};
  live.move(grow);
  live.move(grow);
  live.add_light();
  live.description().lights.back().light.position = Vec3(0, 3, 3);
  live.changed(LiveScene::Change::lights);
  live.prepare();
  const std::string path = test::output_dir("live_scene_save") + "/saved.json";
  save_scene_description(path, live.description());
  const SceneDescription reloaded = load_scene_description(path);
  EXPECT_EQ(test::count_different(render_live(live), render_fresh(reloaded, live.options())), 0);
}

TEST_F(live_scene, an_unknown_object_changes_nothing_and_a_refused_scene_keeps_the_last) {
  LiveScene live(small_showcase_description(), two_threads());
  live.prepare();
  SceneMoves m;
  m.objects = {"ghost"};
  m.rotate_x = 5;
  EXPECT_THROW(live.move(m), InputError);
  const size_t triangles = live.scene().triangles.size();
  const std::string missing = test::output_dir("live_scene_refused") + "/no-such-mesh.obj";
  live.description().objects[2].geometry = MeshFile{missing};
  live.changed(LiveScene::Change::objects);
  EXPECT_THROW(live.prepare(), InputError);
  EXPECT_EQ(live.scene().triangles.size(), triangles);  // the last good scene, still usable
  EXPECT_EQ(test::count_different(render_live(live), render_live(live)), 0);
}

}  // namespace
}  // namespace raystep
