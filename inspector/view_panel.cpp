// The texts over the view: the panel (the selected ray's recorded fields, or the pixel's
// summary) and the status line.
#include <vtkProperty.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "view_impl.hpp"

namespace raystep::inspect {

namespace {

std::string fmt(const char* format, double a, double b) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

}  // namespace

int InspectorWindow::Impl::font_size(double scale) const {
  const int* size = const_cast<vtkRenderWindow*>(window.Get())->GetSize();
  return std::max(10,
                  static_cast<int>(std::lround(scale * std::clamp(size[1] / 58.0, 11.0, 17.0))));
}

std::string InspectorWindow::Impl::filter_string() const {
  std::string s;
  s +=
      filter.generation < 0 ? "all generations" : "generation " + std::to_string(filter.generation);
  s += ", ";
  s += filter.kind < 0 ? "all kinds"
                       : std::string(ray_kind_name(static_cast<RayKind>(filter.kind))) + " rays";
  if (pixel().samples.size() > 1)
    s += filter.sample < 0 ? ", all samples" : ", sample " + std::to_string(filter.sample);
  return s;
}

void InspectorWindow::Impl::update_texts() {
  text->SetInput(panel_string().c_str());
  std::string st =
      std::filesystem::path(tree.path).filename().string() +
      (region ? region_status()
              : "  pixel " + std::to_string(pixel().x) + "," + std::to_string(pixel().y)) +
      "\nview " + name_in(kViewPresetNames, view) + ", " + filter_string();
  if (!tree.spheres.empty()) {
    st += "\nspheres: ";
    st += spheres == SphereMode::tested
              ? (showing_whole() && !pixel_chosen ? "tested (by a chosen pixel's rays)"
                                                  : "tested by the rays shown")
          : spheres == SphereMode::all ? "level " + std::to_string(sphere_level) + " of the tree"
                                       : "off";
  }
  if (focus) st += "\nframed: ray " + std::to_string(focus->id) + " and its subtree (f)";
  st += "\nopacity " + fmt("%.2f", meshes->GetProperty()->GetOpacity(), 0) + "   h: keys";
  status->SetInput(st.c_str());
  help_text->SetVisibility(help);
}

std::string InspectorWindow::Impl::panel_string() const {
  const std::string compared = overlay && show_compare ? overlay->summary() : "";
  if (showing_whole() && !pixel_chosen) return compared + region_panel();
  if (selected) {
    const std::string d = describe_node(tree, pixel(), *selected);
    if (!d.empty()) return compared + d;
  }
  return compared + describe_pixel(tree, pixel(), filter);
}

}  // namespace raystep::inspect
