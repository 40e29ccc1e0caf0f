#pragma once
// The inspector's window: the scene, the camera, the lights and one pixel's rays in 3-D, the
// rendered image beside them, a panel with the selected ray's recorded fields, and the keys of
// docs/inspector.md. The same window renders off screen for --screenshot, and answers
// programmatic clicks (--click-at) for tests. VTK stays inside the view's files (view_impl.hpp).
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "core/image.hpp"
#include "drawing.hpp"

namespace raystep::inspect {

class PixelTracer;
struct Comparison;

enum class ViewPreset { camera, top, side, fit };
enum class SphereMode { tested, all, none };

// The names --view and --spheres use (and the panel, for the view).
inline constexpr NameTable<ViewPreset, 4> kViewPresetNames = {{
    {ViewPreset::camera, "camera"},
    {ViewPreset::top, "top"},
    {ViewPreset::side, "side"},
    {ViewPreset::fit, "fit"},
}};
inline constexpr NameTable<SphereMode, 3> kSphereModeNames = {{
    {SphereMode::tested, "tested"},
    {SphereMode::all, "all"},
    {SphereMode::none, "none"},
}};

// The overlays over the view, each in a corner of the window; keys move and hide them, and the
// fit keeps the drawing out of them.
enum class Overlay { panel, status, legend, image };
constexpr int kOverlayCount = 4;
inline constexpr NameTable<Overlay, kOverlayCount> kOverlayNames = {{
    {Overlay::panel, "panel"},
    {Overlay::status, "status"},
    {Overlay::legend, "legend"},
    {Overlay::image, "image"},
}};
// Clockwise, the order a key moves an overlay in.
enum class Corner { top_left, top_right, bottom_right, bottom_left };

struct ViewOptions {
  ViewPreset view = ViewPreset::fit;
  double opacity = 0.3;  // of the meshes
  SphereMode spheres = SphereMode::tested;
  int sphere_level = 1;  // for SphereMode::all
  int width = 1280, height = 800;
  bool offscreen = false;
  Filter filter;
  std::optional<NodeRef> select;
  // A tree of several pixels is shown whole; --pixel-index chooses one in it at start.
  bool choose_pixel = false;
  bool show_image = true;
  std::array<bool, kOverlayCount> hide{};  // --hide, by Overlay
  // --focus: the view is fitted to this ray and its subtree instead of the whole tree.
  std::optional<NodeRef> focus;
  double zoom = 1.0;  // --zoom: after the fit, this much closer
  // --compare: a second tree of the shown pixel, drawn over the first (compare_layer.hpp). It
  // must outlive the window.
  const Comparison* compare = nullptr;
};

class InspectorWindow {
 public:
  // `image` is the picture shown beside the view (a preview render or --image); it may be empty.
  // The window keeps a reference to it (and to the tree, scene and tracer): they must outlive it.
  InspectorWindow(TreeFile& tree, Scene& scene, PixelTracer& tracer, const Image& image,
                  int pixel_index, const ViewOptions& options);
  ~InspectorWindow();

  void render();
  // Writes what the window shows as a PNG. Throws InputError naming the file on failure.
  void screenshot(const std::string& path);
  // A left click at window pixel (x, y), x right and y down from the top-left corner, as a
  // mouse click does it: on the image it traces that pixel, elsewhere it picks a ray. Returns
  // one line saying what happened ("picked ray 3 (sample 0): refracted", "picked nothing",
  // "traced pixel 120,80: 9 rays").
  std::string click(double x, double y);
  // A key pressed in the window, by its X key name ("g", "Up", "bracketleft", ...).
  void press(const std::string& key);
  // For tests: every visible segment and hit point as projected on the screen (window pixels,
  // top-left origin), and where the image panel is.
  std::string describe_screen();
  // The panel's text as it is now, and the key help when it is shown (h), else "".
  std::string panel_text() const;
  std::string help_text() const;
  // The interactive loop; returns when the window is closed or q is pressed.
  void run();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace raystep::inspect
