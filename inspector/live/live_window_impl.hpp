#pragma once
// The inside of LiveWindow (live_window.hpp), private to its files:
//   live_window.cpp   the window, the image, the texts, the render's passes, the loop
//   live_overlay.cpp  the chosen light drawn over the image (its place, its spot cone)
//   live_keys.cpp     the key table: every key, what it does, and the help made from it
#include <vtkActor2D.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "live/live_window.hpp"
#include "live/render_worker.hpp"
#include "live/tree_windows.hpp"

namespace raystep::inspect {

// A left drag steps the light's chosen field once for every this many window pixels up or down.
constexpr int kDragPixels = 12;

struct LiveWindow::Impl {
  LiveSession& session;
  LiveWindowOptions opt;
  RenderWorker worker;
  TreeWindows trees;

  std::optional<ShownPass> shown;        // the pass on screen
  bool final = false;                    // shown is the last pass of the newest render
  std::vector<std::string> image_saves;  // F2/F3 pressed before the render was final
  bool help = false, menu = false, light_panel = true;
  std::string note;  // what the last key or click did
  bool quit = false;

  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageActor> image_actor;
  vtkSmartPointer<vtkImageData> image_data;
  vtkNew<vtkTextActor> status, panel, help_text, menu_text, note_text;
  vtkNew<vtkPolyData> light_lines;
  vtkNew<vtkActor2D> light_actor;
  vtkSmartPointer<vtkRenderWindowInteractor> interactor;

  Impl(LiveSession& s, const LiveWindowOptions& o);

  // ---- the render (live_window.cpp) ----------------------------------------------------------
  // Stops the render, makes the change, brings the scene up to date and renders it again. Bad
  // input (a scene of the menu that does not load) leaves the scene as it was and says why.
  void change(const std::function<void()>& edit);
  void restart();
  // Shows the newest pass, if there is one; true when it did.
  bool poll();
  void wait_final();
  void upload(const ShownPass& pass);

  // ---- the window's parts (live_window.cpp) -----------------------------------------------
  // Where the image is in the window: its bottom-left corner and its scale (window pixels per
  // image pixel), the image kept whole and centred.
  struct Fit {
    double x0 = 0, y0 = 0, scale = 1;
  };
  Fit fit() const;
  void layout();
  void update_texts();
  std::string pass_text() const;
  std::string click(double x_down, double y_down);
  // A left drag of `steps` steps up (> 0) or down: the light's chosen field stepped as + and -.
  void drag(int steps);
  void write_png(const std::string& path);
  void save_image_now(const std::string& option, const std::string& path);

  // ---- the chosen light over the image (live_overlay.cpp) ----------------------------------
  void update_light_overlay();

  // ---- keys (live_keys.cpp) ----------------------------------------------------------------
  static std::string help_string();
  void key(const std::string& k);
};

// One row of the key table (live_keys.cpp): the X key names, how the help and docs/live.md write
// them, what it does, and the doing (`key` is the name pressed, for rows of two keys).
struct LiveKey {
  std::vector<std::string> keys;
  std::string label;
  std::string does;
  void (*act)(LiveWindow::Impl& w, const std::string& key);
};
const std::vector<LiveKey>& live_key_table();

}  // namespace raystep::inspect
