#pragma once
// raystep-inspect --live SCENE (docs/live.md): the scene opened live, and the headless hooks
// that drive it for tests and scripts, run in the order the command line gives them, each after
// the render before it is final.
#include <string>
#include <vector>

namespace raystep::inspect {

struct LiveStep {
  enum Kind { press, burst, click, drag, screenshot, save_scene, save_image, print_panel } kind;
  std::string value;
};

struct LiveArgs {
  std::string scene;
  std::string size;   // "" : from the image
  std::string stage;  // "" : shadows, as raystep render
  std::vector<LiveStep> steps;
};

// Exit code as main's: 0, or throws InputError for bad input (exit 2).
int run_live(const LiveArgs& args);

}  // namespace raystep::inspect
