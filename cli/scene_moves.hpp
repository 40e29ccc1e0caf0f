#pragma once
// The scene and camera moves of the original program (SPEC 8), as command-line flags.
// Object moves are appended to the chosen objects' transforms (all objects when none is
// named), so --save-scene writes the moved scene; camera moves act on the camera
// (apply_moves, scene/moves.hpp).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "scene/moves.hpp"

namespace raystep::cli {

// The moves themselves are the engine's (scene/moves.hpp), shared with the live mode.
using raystep::apply_moves;
using raystep::SceneMoves;

void add_move_options(CLI::App& app, SceneMoves& m);

}  // namespace raystep::cli
