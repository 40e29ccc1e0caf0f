// Where the overlays sit in the window, the view presets (camera, top, side, fit) and the fit
// that makes the rays and the camera fill the view.
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkRenderWindow.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "layers.hpp"
#include "view_impl.hpp"

namespace raystep::inspect {

std::array<int, 4> InspectorWindow::Impl::image_rect()
    const {  // x0, y0, x1, y1 in display pixels (y up)
  const int* size = const_cast<vtkRenderWindow*>(window.Get())->GetSize();
  const int W = size[0], H = size[1];
  const int margin = std::max(6, W / 160);
  int w = std::min(static_cast<int>(0.3 * W), std::max(tree.camera.width, 160));
  int h = static_cast<int>(std::lround(double(w) * tree.camera.height / tree.camera.width));
  if (h > 0.45 * H) {
    h = static_cast<int>(0.45 * H);
    w = static_cast<int>(std::lround(double(h) * tree.camera.width / tree.camera.height));
  }
  return {W - margin - w, margin, W - margin, margin + h};
}

void InspectorWindow::Impl::layout() {
  const int* size = window->GetSize();
  const int W = size[0], H = size[1];
  const int fs = font_size();
  text->GetTextProperty()->SetFontSize(fs);
  status->GetTextProperty()->SetFontSize(fs);
  help_text->GetTextProperty()->SetFontSize(font_size(1.1));
  caption->GetTextProperty()->SetFontSize(font_size(0.9));
  text->SetDisplayPosition(10, H - 10);
  status->SetDisplayPosition(W - 10, H - 10);
  // The help is a left-aligned block, centred as a whole.
  double box[4] = {0, 0, 0, 0};
  help_text->SetDisplayPosition(0, H / 2);
  help_text->GetBoundingBox(main, box);
  help_text->SetDisplayPosition(std::max(0, static_cast<int>((W - (box[1] - box[0])) / 2)), H / 2);
  const auto r = image_rect();
  panel->SetViewport(double(r[0]) / W, double(r[1]) / H, double(r[2]) / W, double(r[3]) / H);
  caption->SetDisplayPosition(r[2], r[3] + 4);
  const int lw = std::clamp(W / 5, 200, 300),
            lh = static_cast<int>(legend->GetNumberOfEntries() * fs * 1.45);
  legend->GetPositionCoordinate()->SetValue(8, 8);
  legend->GetPosition2Coordinate()->SetValue(lw, lh);
}

void InspectorWindow::Impl::set_view(ViewPreset preset) {
  view = preset;
  vtkCamera* cam = main->GetActiveCamera();
  const Camera& c = tree.camera;
  const Vec3 eye = c.position, fwd = glm::normalize(c.forward), up = glm::normalize(c.up);
  const Vec3 right = glm::normalize(glm::cross(fwd, up));
  const Vec3 world_up = std::abs(up.y) >= 0.5 ? Vec3(0, up.y > 0 ? 1 : -1, 0) : up;
  cam->ParallelProjectionOff();
  if (preset == ViewPreset::camera) {
    const double screen_h = c.screen_width * c.height / c.width;
    cam->SetPosition(eye.x, eye.y, eye.z);
    const Vec3 f = eye + fwd * c.screen_distance;
    cam->SetFocalPoint(f.x, f.y, f.z);
    cam->SetViewUp(up.x, up.y, up.z);
    cam->SetViewAngle(
        std::min(170.0, 2.0 * std::atan(0.5 * screen_h / c.screen_distance) * 180.0 / M_PI * 1.06));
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
  const auto b = bounds_of(fitted_drawing(), c, true);
  const Vec3 centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  const Vec3 from = centre - dir;
  cam->SetFocalPoint(centre.x, centre.y, centre.z);
  cam->SetPosition(from.x, from.y, from.z);
  cam->SetViewUp(view_up.x, view_up.y, view_up.z);
  cam->SetViewAngle(30);
  double bb[6] = {b[0], b[1], b[2], b[3], b[4], b[5]};
  main->ResetCamera(bb);
  fit_points(0.8);
  main->ResetCameraClippingRange();
  apply_visibility();
  update_texts();
}

// Zooms so that the rays' ends and the camera fill `fraction` of the window around its centre
// (ResetCamera fits a bounding sphere, which leaves long thin trees small).
void InspectorWindow::Impl::fit_points(double fraction) {
  std::vector<Vec3> points{tree.camera.position};
  for (const Segment& s : fitted_drawing().segments) {
    points.push_back(s.a);
    points.push_back(s.b);
  }
  const int* size = window->GetSize();
  double largest = 0;
  for (const Vec3& p : points) {
    auto q = project(p);
    if (!q) return;
    largest = std::max({largest, std::abs(q->x - 0.5 * size[0]) / (0.5 * size[0]),
                        std::abs(q->y - 0.5 * size[1]) / (0.5 * size[1])});
  }
  if (largest > 1e-9) main->GetActiveCamera()->Zoom(fraction / largest);
}

}  // namespace raystep::inspect
