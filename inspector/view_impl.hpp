#pragma once
// The inside of InspectorWindow (view.hpp), private to the view's files. One struct holds the
// window's state; its functions are defined by idea, one file each:
//   view_build.cpp   the actors, made once: meshes, rays, camera, lights, legend, texts, image
//   view_layers.cpp  what changes with the pixel, the selection and the filters; visibility
//   view_overlays.cpp  the overlays (panel, status line, legend, image): corners, what they
//                    cover, and the part of the window they leave free
//   view_camera.cpp  the view presets and the fit into the free part, --focus and --zoom
//   view_pick.cpp    world to window pixels, picking, clicks, --print-screen
//   view_panel.cpp   the panel's and the status line's text
//   view_keys.cpp    the key table: every key, what it does, and the help made from it
//   view_region.cpp  a tree of several pixels shown whole, a pixel chosen in it
//   view_screenshot.cpp  writing what the window shows as a PNG
//   view.cpp         the public InspectorWindow and the mouse
#include <vtkActor.h>
#include <vtkGlyph3D.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "compare_layer.hpp"
#include "layers.hpp"
#include "region_bundle.hpp"
#include "scene_link.hpp"
#include "screen_area.hpp"
#include "view.hpp"

class vtkAlgorithmOutput;
class vtkProperty;

namespace raystep::inspect {

// Plain window pixels with y down, for what a person or a test reads off a screenshot.
struct ScreenPoint {
  double x = 0, y = 0, depth = 0;
};

// Small VTK helpers the view's files share (view_build.cpp).
void set_color(vtkProperty* p, const Color& c);
// An actor for poly data whose cells carry RGB colours (`cell_colors`), else one colour.
vtkSmartPointer<vtkActor> actor_for(vtkPolyData* data, bool cell_colors);
// An actor for a filter's output whose points carry RGB colours (`point_colors`).
vtkSmartPointer<vtkActor> actor_for_port(vtkAlgorithmOutput* port, bool point_colors);
void set_input(vtkActor* a, vtkPolyData* data);

struct InspectorWindow::Impl {
  // The layers keys 1 to 9 show and hide, in the keys' order.
  enum Layer {
    kMeshes,
    kRays,
    kHits,
    kNormals,
    kSpheres,
    kLights,
    kCamera,
    kLegend,
    kImage,
    kLayerCount
  };
  static constexpr const char* kLayerNames[kLayerCount] = {
      "meshes", "rays", "hit points", "normals", "spheres", "lights", "camera", "legend", "image"};

  TreeFile& tree;
  Scene& scene;
  PixelTracer& tracer;
  const Image& image;  // the caller's (view.hpp): a copy was 2 MB more at the peak
  int pixel_index = 0;
  ViewOptions opt;

  Filter filter;
  std::optional<NodeRef> selected;
  std::array<bool, kLayerCount> shown{};
  SphereMode spheres = SphereMode::tested;
  int sphere_level = 1;
  ViewPreset view = ViewPreset::fit;
  bool help = false;
  int screenshots = 0;
  bool show_compare = true;                // key 0
  bool panel_on = true, status_on = true;  // keys t and u, --hide
  std::array<Corner, kOverlayCount> corner = {Corner::top_left, Corner::top_right,
                                              Corner::bottom_left, Corner::bottom_right};
  std::optional<NodeRef> focus;            // --focus, key f
  std::vector<std::string> legend_labels;  // the legend's entries as shown
  std::optional<ScreenRect> fitted_area;   // the free part the last fit filled

  std::unique_ptr<CompareOverlay> overlay;  // --compare

  Drawing drawing, full_drawing;
  Lengths lengths;
  double scene_size = 1;

  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> main;
  vtkNew<vtkRenderer> panel;  // the rendered image, layer 1
  vtkSmartPointer<vtkRenderWindowInteractor> interactor;

  vtkSmartPointer<vtkActor> meshes, rays, selection, hits, selected_hit, normals, blockers,
      open_ends;
  // The meshes are drawn in pieces (build_meshes): `meshes` is the first, whose property and
  // visibility the others share.
  std::vector<vtkSmartPointer<vtkActor>> mesh_pieces_after_first;
  vtkSmartPointer<vtkActor> spheres_hit, spheres_miss, spheres_untested;
  vtkSmartPointer<vtkActor> camera_lines, eye, screen_image;
  std::vector<vtkSmartPointer<vtkProp>> light_props;
  std::vector<vtkSmartPointer<vtkProp>> camera_props;
  vtkNew<vtkLegendBoxActor> legend;
  vtkNew<vtkTextActor> text, status, help_text, caption;
  vtkNew<vtkImageActor> image_actor;
  vtkSmartPointer<vtkImageData> image_data;
  vtkSmartPointer<vtkActor> marker;
  vtkNew<vtkGlyph3D> normal_glyph, end_glyph;

  Impl(TreeFile& t, Scene& s, PixelTracer& p, const Image& img, int index, const ViewOptions& o);

  PixelTree& pixel() { return tree.pixels[pixel_index]; }
  const PixelTree& pixel() const { return tree.pixels[pixel_index]; }

  // ---- building (view_build.cpp) -----------------------------------------------------------
  void build();
  void build_meshes();
  void build_rays();
  void build_camera();
  void build_lights();
  void build_legend();
  void build_texts();
  vtkSmartPointer<vtkImageData> image_as_vtk();
  void build_image();

  // ---- what changes with the pixel, the selection and the filters (view_layers.cpp) --------
  void rebuild();
  // The comparison is of one pixel: after a click traced another, it is not drawn.
  bool comparing_this_pixel() const;
  // What the view is fitted to: the rays of both trees.
  Drawing fitted_drawing() const;
  void rebuild_spheres();
  void update_marker();
  void apply_visibility();

  // The legend lists the kinds of ray, points and spheres this pixel's tree has.
  void update_legend();

  // ---- the overlays (view_overlays.cpp) ----------------------------------------------------
  std::array<int, 4> image_rect() const;  // x0, y0, x1, y1 in display pixels (y up)
  void layout();
  void on_resize() { layout(); }
  bool overlay_on(Overlay o) const;
  // What an overlay covers now (window pixels, y down); nullopt when it is hidden or empty.
  std::optional<ScreenRect> overlay_rect(Overlay o);
  // The largest part of the window that no overlay shown covers; with `aspect`, the part that
  // shows a drawing of that width / height largest.
  ScreenRect free_area(double aspect = 0);
  void show_overlay(Overlay o, bool on);
  // To the next corner clockwise; the overlay there takes this one's old corner.
  void move_overlay(Overlay o);

  // ---- views, the fit, --focus and --zoom (view_camera.cpp) --------------------------------
  void set_view(ViewPreset preset);
  // The points the view is fitted to: the rays' ends and the camera; with a focus, the focused
  // ray's ends and, for every ray below it, its origin and what it hit.
  std::vector<Vec3> fit_targets() const;
  // The size of what the focus frames (the diagonal of its box); with no focus, "infinite".
  double focus_extent() const;
  // Zooms and shifts the view so that `points` fill the free part of the window, `zoom` times
  // closer; the shift moves the picture, not the camera (vtkCamera's window centre), so the
  // perspective stays the preset's.
  void fit_into_free_area(const std::vector<Vec3>& points, double zoom);
  // Zooms by `factor` around the free part's centre, keeping the view's direction.
  void zoom_view(double factor);
  // The picture's shift in window pixels (x right, y down), as vtkCamera's window centre.
  std::array<double, 2> picture_shift();
  void set_picture_shift(const std::array<double, 2>& shift);

  // ---- projection and picking (view_pick.cpp) ----------------------------------------------
  std::optional<ScreenPoint> project(const Vec3& p);
  std::optional<std::pair<ScreenPoint, ScreenPoint>> project_segment(Vec3 a, Vec3 b);
  std::vector<OnScreen> on_screen();
  bool on_image(double x_down, double y_down) const;
  std::string click(double x, double y);
  std::string trace_pixel(int x, int y);
  std::string describe_screen();
  std::string describe_compare_screen();

  // ---- the panel's text (view_panel.cpp) ---------------------------------------------------
  int font_size(double scale = 1.0) const;
  std::string filter_string() const;
  void update_texts();
  std::string panel_string() const;

  // ---- keys (view_keys.cpp) ----------------------------------------------------------------
  static std::string help_string();
  void select(std::optional<NodeRef> r);
  void step(const std::string& how);
  int max_generation();
  void key(const std::string& k);

  // ---- a tree of several pixels shown whole (view_region.cpp) ------------------------------
  // The file's pixels drawn together, made once when it has more than one; null otherwise.
  std::unique_ptr<RegionBundle> region;
  bool whole = false;         // key w: the bundle shown whole, else the shown pixel alone
  bool pixel_chosen = false;  // in the whole view: pixel() is chosen, its rays highlighted
  std::optional<Filter> region_filter;  // the filter the bundle's layers were last made with
  RegionBundle::Shown region_shown;     // what that filter shows
  vtkSmartPointer<vtkActor> region_rays, region_hits, region_normals, region_blockers, region_ends;
  // The chosen pixel over the bundle, in a renderer of its own in front (layer 2).
  vtkNew<vtkRenderer> region_front;
  vtkSmartPointer<vtkActor> region_halo, region_front_selection, region_front_rays,
      region_front_hits;
  vtkNew<vtkGlyph3D> region_end_glyph;

  // The bundle is drawn: the view is whole and the pixel shown is one of the file's (a pixel
  // traced here by a click on the image is shown alone).
  bool showing_whole() const;
  void build_region();
  // From rebuild(): the bundle's layers again only when the filter changed; the chosen pixel's
  // halo always (one pixel's work).
  void update_region();
  void region_visibility();
  // To the next (+1) or previous (-1) pixel in the file's order, chosen.
  void step_pixel(int by);
  void toggle_whole();
  // Esc with no ray selected: back to the whole bundle with no pixel chosen.
  bool unchoose_pixel();
  // A click in the whole view: picks among all the pixels' rays (view_pick.cpp calls it).
  std::string click_region(double x, double y);
  // --print-screen's segments, hits and styles of the whole bundle, each with its pixel.
  std::string describe_region_screen();
  std::string region_panel() const;
  // The image's marker with no pixel chosen: the region's outline.
  void region_marker();
  std::string region_status() const;

  // ---- screenshots (view_screenshot.cpp) ---------------------------------------------------
  void write_png(const std::string& path);
};

// One row of the key table (view_keys.cpp): the X key names that do it, how the help writes
// them, what it does, and the doing. The keys and the help are both made from the table, so
// they cannot disagree.
struct KeyBinding {
  std::vector<std::string> keys;  // X key names: "p", "Up", "bracketleft"
  std::string label;              // as the help shows them: "p / Up"
  std::string does;               // what the help says it does
  // Does it; `key` is the name pressed, for rows of more than one key ("+" and "-").
  void (*act)(InspectorWindow::Impl& view, const std::string& key);
};
const std::vector<KeyBinding>& key_table();

}  // namespace raystep::inspect
