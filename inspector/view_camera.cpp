// The view presets (camera, top, side, fit) and the fit: the rays and the camera, or with
// --focus / key f one ray and its subtree, fill the part of the window the overlays leave free
// (view_overlays.cpp), --zoom / keys z and Z times closer.
#include <vtkCamera.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "layers.hpp"
#include "view_impl.hpp"

namespace raystep::inspect {

void InspectorWindow::Impl::set_view(ViewPreset preset) {
  view = preset;
  vtkCamera* cam = main->GetActiveCamera();
  cam->SetWindowCenter(0, 0);
  const Camera& c = tree.camera;
  const Vec3 eye = c.position, fwd = glm::normalize(c.forward), up = glm::normalize(c.up);
  const Vec3 right = glm::normalize(glm::cross(fwd, up));
  const Vec3 world_up = std::abs(up.y) >= 0.5 ? Vec3(0, up.y > 0 ? 1 : -1, 0) : up;
  cam->ParallelProjectionOff();
  if (preset == ViewPreset::camera) {
    // The traced camera itself: only a focus or a zoom changes what it frames.
    const double screen_h = c.screen_width * c.height / c.width;
    cam->SetPosition(eye.x, eye.y, eye.z);
    const Vec3 f = eye + fwd * c.screen_distance;
    cam->SetFocalPoint(f.x, f.y, f.z);
    cam->SetViewUp(up.x, up.y, up.z);
    cam->SetViewAngle(
        std::min(170.0, 2.0 * std::atan(0.5 * screen_h / c.screen_distance) * 180.0 / M_PI * 1.06));
    if (focus) {
      fit_into_free_area(fit_targets(), opt.zoom);
    } else if (opt.zoom != 1.0) {
      zoom_view(opt.zoom);
    }
    main->ResetCameraClippingRange();
    apply_visibility();
    update_texts();
    return;
  }
  Vec3 dir, view_up = world_up;
  if (preset == ViewPreset::top) {
    dir = -world_up;
    Vec3 ahead = fwd - glm::dot(fwd, world_up) * world_up;
    view_up = glm::length(ahead) > 1e-6 ? glm::normalize(ahead) : right;
  } else if (preset == ViewPreset::side) {
    dir = -right;
  } else {
    const double az = 40 * M_PI / 180, el = 28 * M_PI / 180;
    Vec3 d = glm::normalize(fwd * std::cos(az) + right * std::sin(az));
    dir = glm::normalize(d * std::cos(el) - world_up * std::sin(el));
  }
  const std::vector<Vec3> points = fit_targets();
  Vec3 lo(1e300), hi(-1e300);
  for (const Vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  // A single point (a ray of length 0) still gets a box to look at.
  const Vec3 pad(std::max(1e-3 * scene_size, 0.02 * glm::length(hi - lo)));
  lo -= pad;
  hi += pad;
  const Vec3 centre = 0.5 * (lo + hi);
  const Vec3 from = centre - dir;
  cam->SetFocalPoint(centre.x, centre.y, centre.z);
  cam->SetPosition(from.x, from.y, from.z);
  cam->SetViewUp(view_up.x, view_up.y, view_up.z);
  cam->SetViewAngle(30);
  double bb[6] = {lo.x, hi.x, lo.y, hi.y, lo.z, hi.z};
  main->ResetCamera(bb);
  fit_into_free_area(points, opt.zoom);
  main->ResetCameraClippingRange();
  apply_visibility();
  update_texts();
}

std::vector<Vec3> InspectorWindow::Impl::fit_targets() const {
  std::vector<Vec3> points;
  if (focus) {
    // The focused ray and its descendants, by the children each ray records.
    const Sample& s = pixel().samples[focus->sample];
    std::vector<bool> below(s.rays.size(), false);
    std::vector<int> todo{focus->id};
    while (!todo.empty()) {
      const int id = todo.back();
      todo.pop_back();
      if (id < 0 || id >= static_cast<int>(s.rays.size()) || below[id]) continue;
      below[id] = true;
      for (int child : s.rays[id].children) todo.push_back(child);
    }
    // The rays below frame where they start and what they hit: a feeler that reaches its light
    // and a ray that hit nothing leave the frame (their ends say nothing about this subtree).
    for (const Segment& seg : full_drawing.segments) {
      if (seg.node.sample != focus->sample || !below[seg.node.id]) continue;
      points.push_back(seg.a);
      const bool leaves = seg.open || seg.style == Style::shadow;
      if (seg.node.id == focus->id || !leaves) points.push_back(seg.b);
    }
    if (!points.empty()) return points;
  }
  points.push_back(tree.camera.position);
  for (const Segment& seg : fitted_drawing().segments) {
    points.push_back(seg.a);
    points.push_back(seg.b);
  }
  return points;
}

double InspectorWindow::Impl::focus_extent() const {
  if (!focus) return 1e300;
  Vec3 lo(1e300), hi(-1e300);
  for (const Vec3& p : fit_targets()) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return std::max(1e-3 * scene_size, glm::length(hi - lo));
}

void InspectorWindow::Impl::fit_into_free_area(const std::vector<Vec3>& points, double zoom) {
  vtkCamera* cam = main->GetActiveCamera();
  cam->SetWindowCenter(0, 0);
  // Where the points are now (behind the eye, as in the camera view, they cannot be fitted).
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Vec3& p : points) {
    const auto q = project(p);
    if (!q) continue;
    x0 = std::min(x0, q->x);
    x1 = std::max(x1, q->x);
    y0 = std::min(y0, q->y);
    y1 = std::max(y1, q->y);
  }
  if (x0 > x1) return;
  // Inside the free part, with a margin so that arrowheads and hit dots stay in it too.
  ScreenRect target = free_area(std::max(1.0, x1 - x0) / std::max(1.0, y1 - y0));
  fitted_area = target;
  const double margin = std::max(8.0, 0.05 * std::min(target.width(), target.height()));
  target = {target.x0 + margin, target.y0 + margin, target.x1 - margin, target.y1 - margin};
  if (target.width() <= 1 || target.height() <= 1) return;
  const double scale = zoom * std::min(target.width() / std::max(1.0, x1 - x0),
                                       target.height() / std::max(1.0, y1 - y0));
  // A zoom scales the picture about the window's centre; the shift then takes the points'
  // centre to the free part's centre.
  const int* size = window->GetSize();
  const double cx = 0.5 * size[0], cy = 0.5 * size[1];
  cam->Zoom(scale);
  const double mx = cx + scale * (0.5 * (x0 + x1) - cx), my = cy + scale * (0.5 * (y0 + y1) - cy);
  set_picture_shift({0.5 * (target.x0 + target.x1) - mx, 0.5 * (target.y0 + target.y1) - my});
}

void InspectorWindow::Impl::zoom_view(double factor) {
  const ScreenRect free = fitted_area ? *fitted_area : free_area();
  const int* size = window->GetSize();
  // The free part's centre stays where it is: a point at offset u from the window's centre
  // goes to factor * (u - shift) + shift', and for that centre that must be u again.
  const double ux = 0.5 * (free.x0 + free.x1) - 0.5 * size[0],
               uy = 0.5 * (free.y0 + free.y1) - 0.5 * size[1];
  const auto s = picture_shift();
  main->GetActiveCamera()->Zoom(factor);
  set_picture_shift({ux - factor * (ux - s[0]), uy - factor * (uy - s[1])});
  main->ResetCameraClippingRange();
}

// vtkCamera's window centre moves the frustum: a window centre of (1, 0) shows the world half a
// window to the left, so the picture's shift is minus the window centre, in half-windows.
std::array<double, 2> InspectorWindow::Impl::picture_shift() {
  const double* w = main->GetActiveCamera()->GetWindowCenter();
  const int* size = window->GetSize();
  return {-w[0] * 0.5 * size[0], w[1] * 0.5 * size[1]};
}

void InspectorWindow::Impl::set_picture_shift(const std::array<double, 2>& shift) {
  const int* size = window->GetSize();
  main->GetActiveCamera()->SetWindowCenter(-shift[0] / (0.5 * size[0]), shift[1] / (0.5 * size[1]));
}

}  // namespace raystep::inspect
