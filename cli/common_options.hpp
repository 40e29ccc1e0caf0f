#pragma once
// The options `raystep render` and `raystep trace` share: the scene, the stage and its
// switches, the image size, and the camera and object moves of SPEC 8.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/output_target.hpp"
#include "render/options.hpp"
#include "scene/description.hpp"
#include "scene/run_files.hpp"
#include "scene/scene.hpp"
#include "scene_moves.hpp"

namespace raystep::cli {

struct CommonOptions {
  std::string scene_path;
  std::string stage = stage_name(Stage::shadows);
  int width = 0, height = 0;  // 0: as the scene says
  int depth = 5;
  double min_weight = 1.0 / 255.0;
  std::string transparency = transparency_name(TransparencyModel::refraction);
  bool no_shadows = false;
  bool aa = false;
  int threads = 0;
  std::string accel = accel_name(AccelKind::automatic);
  std::string texture_filter = texture_filter_name(TextureFilter::mipmap);
  std::string sphere_order = sphere_order_name(true);
  double screen_distance = 0;  // 0: as the scene says
  SceneMoves moves;
};

void add_common_options(CLI::App& app, CommonOptions& o);

// Turns the parsed strings into engine options; throws InputError ("command line") on a bad
// value the parser could not catch.
RenderOptions to_render_options(const CommonOptions& o);

// Loads the scene, applies the size and moves, and prints warnings to stderr.
SceneDescription load_and_move(const CommonOptions& o);

// A number from min to max. CLI::Range lets NaN through: every comparison with NaN is false,
// so `x < min || x > max` never holds for it, and a NaN move would be saved as `null`.
CLI::Validator finite_range(double min, double max);

// The files the run reads, which no output may be (check_output_target): the engine's
// (scene/run_files.hpp), also the live mode's.
using raystep::input_files;
using raystep::textures_read;

// How much memory the run may have, for out-of-memory messages: "the 1.4 GiB limit of
// ulimit -v" when the process has one, else "the memory of this machine".
std::string memory_limit_text();

// Runs `run`; running out of memory, or of room for threads, anywhere in it is bad input that
// names the scene and the limit (exit code 2), not a std::terminate or a bare "bad_alloc".
int run_within_limits(const std::string& scene_path, const std::function<int()>& run);

}  // namespace raystep::cli
