#pragma once
// The scene and camera moves of the original program (SPEC 8), as command-line flags.
// Object moves are appended to the chosen objects' transforms (all objects when none is
// named), so --save-scene writes the moved scene; camera moves act on the camera.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "scene/description.hpp"

namespace raystep::cli {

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
};

void add_move_options(CLI::App& app, SceneMoves& m);
void apply_moves(const SceneMoves& m, SceneDescription& d);

}  // namespace raystep::cli
