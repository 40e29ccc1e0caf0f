#pragma once
// What a live session edits and how each key edits it (docs/live.md), with no VTK: the scene
// being shown (LiveScene, rebuilt only as far as a change needs), the steps, the light panel,
// the scene menu, and the saving of scenes and images. The window (live_window.hpp) calls these
// between stopping the render and starting the next one.
#include <memory>
#include <string>

#include "core/image.hpp"
#include "live/light_panel.hpp"
#include "live/live_scene.hpp"
#include "live/live_steps.hpp"
#include "live/scene_menu.hpp"

namespace raystep::inspect {

class LiveSession {
 public:
  // Builds the scene (InputError as build_scene throws it).
  LiveSession(SceneDescription description, const RenderOptions& options, SceneMenu menu);

  LiveScene& live() { return *live_; }
  const LiveScene& live() const { return *live_; }
  SceneDescription& description() { return live_->description(); }
  const SceneDescription& description() const { return live_->description(); }
  const RenderOptions& options() const { return live_->options(); }

  // ---- the moves of the original program (coursework §8) ----------------------------------
  void move(LiveMove move, int direction);
  void toggle_move_lights() { move_lights_ = !move_lights_; }
  bool move_lights() const { return move_lights_; }
  void finer_steps() { steps_.finer(); }
  void coarser_steps() { steps_.coarser(); }
  const LiveSteps& steps() const { return steps_; }

  // ---- the render's options ------------------------------------------------------------------
  void next_stage(int by);  // within primary ... hierarchies, no wrapping
  void toggle_antialias();
  void toggle_shadows();
  void next_transparency();
  void change_depth(int by);  // within 0 and the scene format's limit
  void next_accelerator();    // auto, brute, spheres, bvh (and embree when built with it)
  void next_texture_filter();
  // Doubles (+1) or halves (-1) the image's width and height, within 16 pixels a side and the
  // render limits; returns false when the limit stops it.
  bool change_resolution(int by);
  void change_screen_distance(int by);  // h times or divided by the scale step

  // ---- the lights (light_panel.hpp) --------------------------------------------------------
  LightPanel& light_panel() { return panel_; }
  const LightPanel& light_panel() const { return panel_; }
  bool step_light(int sign);
  void add_light();
  bool delete_light();

  // ---- the scene menu (scene_menu.hpp) -----------------------------------------------------
  const SceneMenu& menu() const { return menu_; }
  // Opens the next (+1) or previous (-1) scene; on bad input the current scene stays and the
  // InputError is thrown on.
  void next_scene(int by);
  // Doubles or halves the random triangles (only when they are shown); false otherwise.
  bool scale_triangles(int by);

  // ---- saving ----------------------------------------------------------------------------------
  // The scene as it is now, in the format of --save-scene (scene_json.hpp), after the same
  // check as raystep's outputs (core/output_target.hpp): never over one of the scene's files.
  void save_scene(const std::string& option, const std::string& path) const;
  // The final image, as `raystep render -o` writes it (sRGB PNG, atomic).
  void save_image(const std::string& option, const std::string& path, const Image& image) const;

  // The status line: the scene, the stage and options, the steps.
  std::string status() const;

 private:
  void open(SceneDescription description);

  RenderOptions start_options_;
  std::unique_ptr<LiveScene> live_;
  LiveSteps steps_;
  bool move_lights_ = false;
  LightPanel panel_;
  SceneMenu menu_;
};

// A name for the next file of a key's save in the current folder: PREFIX-N.EXT, N past the files
// that exist, so that no session overwrites another's.
std::string next_free_name(const std::string& prefix, const std::string& extension);

}  // namespace raystep::inspect
