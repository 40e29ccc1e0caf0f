// From the world to window pixels (x right, y down, as a screenshot is read), and back: a click
// picks the ray drawn nearest it, or traces the pixel of the image under it. --print-screen
// prints the same projected positions for the tests.
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "view_impl.hpp"

namespace raystep::inspect {

namespace {

constexpr double kPickTolerance = 8.0;  // pixels

}  // namespace

// World point -> window pixel (x right, y down); nullopt behind the eye.
std::optional<ScreenPoint> InspectorWindow::Impl::project(const Vec3& p) {
  const int* size = window->GetSize();
  vtkMatrix4x4* m = main->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      main->GetTiledAspectRatio(), -1, 1);
  const double in[4] = {p.x, p.y, p.z, 1.0};
  double out[4];
  m->MultiplyPoint(in, out);
  if (out[3] <= 1e-12) return std::nullopt;
  ScreenPoint s;
  s.x = (out[0] / out[3] + 1.0) * 0.5 * size[0];
  s.y = size[1] - (out[1] / out[3] + 1.0) * 0.5 * size[1];
  s.depth = out[2] / out[3];
  return s;
}

// The part of a segment in front of the near plane, projected.
std::optional<std::pair<ScreenPoint, ScreenPoint>> InspectorWindow::Impl::project_segment(Vec3 a,
                                                                                          Vec3 b) {
  vtkMatrix4x4* m = main->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      main->GetTiledAspectRatio(), -1, 1);
  auto clip_d = [&](const Vec3& p) {
    const double in[4] = {p.x, p.y, p.z, 1.0};
    double out[4];
    m->MultiplyPoint(in, out);
    return out[2] + out[3];  // >= 0 in front of the near plane
  };
  const double da = clip_d(a), db = clip_d(b);
  if (da < 0 && db < 0) return std::nullopt;
  if (da < 0) a = a + (b - a) * (da / (da - db)) * 1.000001;
  if (db < 0) b = b + (a - b) * (db / (db - da)) * 1.000001;
  auto pa = project(a), pb = project(b);
  if (!pa || !pb) return std::nullopt;
  return std::make_pair(*pa, *pb);
}

std::vector<OnScreen> InspectorWindow::Impl::on_screen() {
  std::vector<OnScreen> items;
  if (shown[kRays]) {
    for (const Segment& s : drawing.segments) {
      auto p = project_segment(s.a, s.b);
      if (!p) continue;
      items.push_back({s.node, false, p->first.x, p->first.y, p->second.x, p->second.y,
                       std::min(p->first.depth, p->second.depth)});
    }
  }
  if (shown[kHits]) {
    for (const HitPoint& h : drawing.hits) {
      auto p = project(h.point);
      if (!p) continue;
      items.push_back({h.node, true, p->x, p->y, p->x, p->y, p->depth});
    }
  }
  return items;
}

bool InspectorWindow::Impl::on_image(double x_down, double y_down) const {
  if (!(shown[kImage] && image.width() > 0)) return false;
  const int* size = const_cast<vtkRenderWindow*>(window.Get())->GetSize();
  const auto r = image_rect();
  const double y_up = size[1] - y_down;
  return x_down >= r[0] && x_down < r[2] && y_up >= r[1] && y_up < r[3];
}

std::string InspectorWindow::Impl::click(double x, double y) {
  const int* size = window->GetSize();
  if (on_image(x, y)) {
    panel->SetDisplayPoint(x, size[1] - 1 - y, 0);
    panel->DisplayToWorld();
    double w[4];
    panel->GetWorldPoint(w);
    if (w[3] != 0) {
      for (int k = 0; k < 3; ++k) w[k] /= w[3];
    }
    const int px = static_cast<int>(std::floor(w[0]));
    const int py = static_cast<int>(std::floor(tree.camera.height - w[1]));
    if (px < 0 || py < 0 || px >= tree.camera.width || py >= tree.camera.height)
      return "clicked beside the image";
    return trace_pixel(px, py);
  }
  if (showing_whole()) return click_region(x, y);  // among every pixel's rays (view_region.cpp)
  const auto picked = pick_on_screen(on_screen(), x, y, kPickTolerance);
  selected = picked;
  rebuild();
  if (!picked) return "picked nothing";
  const RayNode& n = pixel().samples[picked->sample].rays[picked->id];
  return "picked ray " + std::to_string(picked->id) + " (sample " + std::to_string(picked->sample) +
         "): " + ray_kind_name(n.start.kind);
}

std::string InspectorWindow::Impl::trace_pixel(int x, int y) {
  tree.pixels.push_back(tracer.trace(x, y));
  pixel_index = static_cast<int>(tree.pixels.size()) - 1;
  selected.reset();
  filter.sample = -1;
  rebuild();
  size_t rays_count = 0;
  for (const Sample& s : pixel().samples) rays_count += s.rays.size();
  return "traced pixel " + std::to_string(x) + "," + std::to_string(y) + ": " +
         std::to_string(rays_count) + " rays";
}

std::string InspectorWindow::Impl::describe_screen() {
  main->ResetCameraClippingRange();
  std::string out;
  char line[256];
  // A region shown whole: every pixel's segments and hits, each with its pixel.
  const bool one_pixel = !showing_whole();
  if (!one_pixel) out += describe_region_screen();
  for (const OnScreen& s : on_screen()) {
    if (!one_pixel) break;
    const RayNode& n = pixel().samples[s.node.sample].rays[s.node.id];
    if (s.point) {
      std::snprintf(line, sizeof line, "hit %d %d %.2f %.2f\n", s.node.sample, s.node.id, s.x0,
                    s.y0);
    } else {
      std::snprintf(line, sizeof line, "segment %d %d %s %.2f %.2f %.2f %.2f\n", s.node.sample,
                    s.node.id, ray_kind_name(n.start.kind), s.x0, s.y0, s.x1, s.y1);
    }
    out += line;
  }
  // Segments' styles (a blocked feeler is red up to its blocker) in drawing order.
  for (const Segment& s : drawing.segments) {
    auto p = project_segment(s.a, s.b);
    if (!p || !shown[kRays] || !one_pixel) continue;
    std::snprintf(line, sizeof line, "style %d %d %s %.2f %.2f %.2f %.2f\n", s.node.sample,
                  s.node.id, style_name(s.style), p->first.x, p->first.y, p->second.x, p->second.y);
    out += line;
  }
  if (overlay && show_compare) out += describe_compare_screen();
  // The overlays shown, the part of the window they leave free, the eye, the legend's entries.
  for (const auto& [o, name] : kOverlayNames) {
    if (const auto r = overlay_rect(o)) {
      std::snprintf(line, sizeof line, "overlay %s %.2f %.2f %.2f %.2f\n", name, r->x0, r->y0,
                    r->x1, r->y1);
      out += line;
    }
  }
  const ScreenRect free = fitted_area ? *fitted_area : free_area();
  std::snprintf(line, sizeof line, "free %.2f %.2f %.2f %.2f\n", free.x0, free.y0, free.x1,
                free.y1);
  out += line;
  if (shown[kCamera]) {
    if (const auto eye = project(tree.camera.position)) {
      std::snprintf(line, sizeof line, "eye %.2f %.2f\n", eye->x, eye->y);
      out += line;
    }
  }
  if (overlay_on(Overlay::legend)) {
    for (const std::string& label : legend_labels) out += "legend " + label + "\n";
  }
  if (shown[kImage] && image.width() > 0) {
    // Where the image's corners are drawn (the panel leaves a thin frame around it).
    const int* size = window->GetSize();
    double corner[2][2];
    const double world[2][2] = {{0.0, double(tree.camera.height)},
                                {double(tree.camera.width), 0.0}};
    for (int c = 0; c < 2; ++c) {
      panel->SetWorldPoint(world[c][0], world[c][1], 0, 1);
      panel->WorldToDisplay();
      double d[3];
      panel->GetDisplayPoint(d);
      corner[c][0] = d[0];
      corner[c][1] = size[1] - 1 - d[1];
    }
    std::snprintf(line, sizeof line, "image %.2f %.2f %.2f %.2f %d %d\n", corner[0][0],
                  corner[0][1], corner[1][0], corner[1][1], tree.camera.width, tree.camera.height);
    out += line;
  }
  return out;
}

// The compared tree: "compare segment SAMPLE ID KIND x0 y0 x1 y1" per segment drawn, and
// "compare first SAMPLE ID" for the highlighted ray.
std::string InspectorWindow::Impl::describe_compare_screen() {
  std::string out;
  char line[256];
  const PixelTree& p = opt.compare->pixel();
  if (shown[kRays]) {
    for (const Segment& s : overlay->drawing().segments) {
      auto q = project_segment(s.a, s.b);
      if (!q) continue;
      std::snprintf(line, sizeof line, "compare segment %d %d %s %.2f %.2f %.2f %.2f\n",
                    s.node.sample, s.node.id,
                    ray_kind_name(p.samples[s.node.sample].rays[s.node.id].start.kind), q->first.x,
                    q->first.y, q->second.x, q->second.y);
      out += line;
    }
  }
  if (const auto f = overlay->highlighted()) {
    std::snprintf(line, sizeof line, "compare first %d %d\n", f->sample, f->id);
    out += line;
  }
  return out;
}

}  // namespace raystep::inspect
