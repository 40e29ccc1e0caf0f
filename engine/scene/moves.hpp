#pragma once
// The scene and camera moves of the original program (coursework §8; docs/camera.md), as one
// change to a description: the command line's flags (cli/scene_moves.hpp) and the live mode's
// keys (live/live_scene.hpp) both apply them here, so a key pressed N times and a flag of N
// times the step move the scene the same way. Object moves are appended to the chosen objects'
// transforms (all objects when none is named), so a saved scene holds them; camera moves act on
// the camera, which is then stored by direction and up (look_at dropped).
#include <string>
#include <vector>

#include "scene/description.hpp"

namespace raystep {

struct SceneMoves {
  // Objects: applied in this order: scale, rotate about X, Y, Z (about the world origin),
  // translate.
  std::vector<std::string> objects;
  double scale = 1.0;
  double rotate_x = 0, rotate_y = 0, rotate_z = 0;  // degrees
  std::vector<double> translate;                    // x, y, z
  bool move_lights = false;                         // move the lights with the objects
  // Camera: applied in this order: turns (right, up), roll, then moves.
  double turn_right = 0, turn_up = 0, roll = 0;  // degrees
  double move_right = 0, move_up = 0, move_forward = 0;

  bool moves_objects() const;  // scale, a rotation or a translation
  bool moves_camera() const;   // a turn, the roll or a move
};

// Throws InputError("command line", "--object", ...) for a name no object of `d` has.
void apply_moves(const SceneMoves& m, SceneDescription& d);

}  // namespace raystep
