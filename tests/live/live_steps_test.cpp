// The live keys' steps (live/live_steps.hpp): a power of two of the scene's size for distances,
// so N presses add up exactly; finer and coarser halve and double within bounds.
#include "live/live_steps.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scene/build.hpp"
#include "scene/random_triangles_scene.hpp"

namespace raystep {
namespace {

TEST(live_steps, the_distance_step_is_a_power_of_two_near_a_twentieth_of_the_scene) {
  // Triangles in [-1, 1]^3: a diagonal of about 2 sqrt(3) = 3.46, a twentieth 0.17: 0.125.
  const Scene s = build_scene(random_triangles_scene(200, 4));
  EXPECT_EQ(distance_step_for(s), 0.125);
  EXPECT_EQ(distance_step_for(Scene{}), kStepDistanceFallback);
  const LiveSteps steps = LiveSteps::for_scene(s);
  EXPECT_EQ(steps.degrees, kStepDegrees);
  EXPECT_EQ(steps.scale, kStepScale);
  EXPECT_EQ(steps.distance, 0.125);
}

TEST(live_steps, finer_and_coarser_halve_and_double_and_stop_at_their_bounds) {
  LiveSteps s;
  s.finer();
  EXPECT_EQ(s.degrees, 2.5);
  EXPECT_EQ(s.distance, kStepDistanceFallback / 2);
  EXPECT_NEAR(s.scale * s.scale, kStepScale, 1e-15);
  s.coarser();
  s.coarser();
  EXPECT_EQ(s.degrees, 10.0);
  for (int i = 0; i < 100; ++i) s.coarser();
  EXPECT_EQ(s.degrees, kStepDegrees * 16);
  EXPECT_LE(s.scale, 4.0);
  for (int i = 0; i < 200; ++i) s.finer();
  EXPECT_EQ(s.degrees, kStepDegrees / 64);
  EXPECT_GT(s.scale, 1.0);
  EXPECT_GT(s.distance, 0.0);
}

TEST(live_steps, one_press_sets_one_move_of_one_step_either_way) {
  LiveSteps s;
  s.distance = 0.5;
  EXPECT_EQ(step_moves(LiveMove::turn_right, -1, s).turn_right, -kStepDegrees);
  EXPECT_EQ(step_moves(LiveMove::roll, +1, s).roll, kStepDegrees);
  EXPECT_EQ(step_moves(LiveMove::move_forward, -1, s).move_forward, -0.5);
  EXPECT_EQ(step_moves(LiveMove::translate_z, +1, s).translate, (std::vector<double>{0, 0, 0.5}));
  EXPECT_EQ(step_moves(LiveMove::scale, -1, s).scale, 1.0 / kStepScale);
  const SceneMoves m = step_moves(LiveMove::rotate_x, +1, s);
  EXPECT_TRUE(m.moves_objects());
  EXPECT_FALSE(m.moves_camera());
  EXPECT_TRUE(step_moves(LiveMove::move_up, +1, s).moves_camera());
}

}  // namespace
}  // namespace raystep
