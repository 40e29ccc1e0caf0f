#pragma once
// The step of each key of the live mode (docs/live.md): how far one press turns, moves or scales.
// The keys build a SceneMoves of one step (step_moves) and give it to LiveScene::move, which
// applies it with apply_moves, so N presses move the scene as the command line's flag of N
// steps does (scene/moves.hpp).
#include "scene/moves.hpp"
#include "scene/scene.hpp"

namespace raystep {

// 5 degrees: 72 presses turn the camera all the way round, and a turn small enough to keep
// sight of what was in view; a binary-exact multiple (5 = 101b), so N presses sum to exactly N * 5.
inline constexpr double kStepDegrees = 5.0;
// 1.1: a tenth bigger a press, the usual zoom step of viewers; seven presses double the size.
inline constexpr double kStepScale = 1.1;
// Distances: a fixed unit fits no scene (the showcase is a few units across, a scanned mesh may
// be a thousand), so the step is a fraction of the scene's size: about 1/20 of the diagonal of
// the box round its triangles, rounded down to a power of two, so that 20 presses cross the
// scene and N presses sum exactly to N steps (and halving or doubling keeps it exact).
inline constexpr double kStepSceneFraction = 1.0 / 20.0;
// What a scene with no triangles (or a degenerate box) gets.
inline constexpr double kStepDistanceFallback = 0.25;

// The distance step of a scene: the power of two at or below kStepSceneFraction of its box.
double distance_step_for(const Scene& scene);

// The current steps; `[` and `]` (say) make them finer and coarser.
struct LiveSteps {
  double degrees = kStepDegrees;
  double scale = kStepScale;  // the factor of one press (its inverse for the opposite key)
  double distance = kStepDistanceFallback;

  static LiveSteps for_scene(const Scene& scene);  // the defaults, distance from the scene
  void finer();    // half the angle and distance, the square root of the scale factor
  void coarser();  // twice the angle and distance, the scale factor squared (within bounds)
};

// What one press can do: the original's moves (coursework §8).
// clang-format off
enum class LiveMove {
  turn_right, turn_up, roll, move_right, move_up, move_forward,                // the camera
  rotate_x, rotate_y, rotate_z, translate_x, translate_y, translate_z, scale,  // the objects
};
// clang-format on

// One press of `move` as a SceneMoves: direction +1 or -1 (left, down, back, anticlockwise,
// smaller). The objects (none: all) and move_lights are the caller's to fill in.
SceneMoves step_moves(LiveMove move, int direction, const LiveSteps& steps);

}  // namespace raystep
