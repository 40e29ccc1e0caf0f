#pragma once
// The options `raystep render` and `raystep trace` share: the scene, the stage and its
// switches, the image size, and the camera and object moves of SPEC 8.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "render/options.hpp"
#include "scene/description.hpp"
#include "scene_moves.hpp"

namespace raystep::cli {

struct CommonOptions {
  std::string scene_path;
  std::string stage = "shadows";
  int width = 0, height = 0;  // 0: as the scene says
  int depth = 5;
  std::string transparency = "refraction";
  bool no_shadows = false;
  bool aa = false;
  int threads = 0;
  std::string accel = "auto";
  std::string texture_filter = "mipmap";
  std::string sphere_order = "nearest-first";
  double screen_distance = 0;  // 0: as the scene says
  SceneMoves moves;
};

void add_common_options(CLI::App& app, CommonOptions& o);

// Turns the parsed strings into engine options; throws InputError ("command line") on a bad
// value the parser could not catch.
RenderOptions to_render_options(const CommonOptions& o);

// Loads the scene, applies the size and moves, and prints warnings to stderr.
SceneDescription load_and_move(const CommonOptions& o);

}  // namespace raystep::cli
