// The chosen light over the live image (docs/live.md#the-light-panel): a cross where the light
// is, and for a spot its cone -- the circle its edge makes as far along its axis as the scene's
// centre lies, and four lines from the light to that circle -- projected with the scene's camera
// onto the image, so a student sees where the edit moves the light and what the cone covers.
#include <vtkCellArray.h>
#include <vtkPoints.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "live/live_window_impl.hpp"

namespace raystep::inspect {

namespace {

constexpr int kCircleSegments = 48;

// Where a world point falls in the image, in image pixels from its top-left corner (as
// Camera::ray_through takes them); nothing for a point behind the eye.
std::optional<Vec2> project(const Camera& c, const Vec3& p) {
  const Vec3 d = p - c.position;
  const double depth = glm::dot(d, c.forward);
  if (depth <= 1e-9) return std::nullopt;
  const double screen_height = c.screen_width * c.height / c.width;
  const double sx = c.screen_distance * glm::dot(d, c.right()) / depth;
  const double sy = c.screen_distance * glm::dot(d, c.up) / depth;
  return Vec2((sx / c.screen_width + 0.5) * c.width, (0.5 - sy / screen_height) * c.height);
}

}  // namespace

void LiveWindow::Impl::update_light_overlay() {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines, verts;
  const SceneDescription& d = session.description();
  const int chosen = session.light_panel().chosen();
  if (light_panel && chosen >= 0 && chosen < static_cast<int>(d.lights.size())) {
    const Camera& camera = session.live().scene().camera;
    const Fit f = fit();
    const double H = shown ? shown->image.height() : camera.height;
    const double W = shown ? shown->image.width() : camera.width;
    // Image pixels (y down) to window pixels (y up, as VTK's 2-D actors take them).
    auto to_window = [&](const Vec2& p) {
      const double s = f.scale * W / camera.width;
      return points->InsertNextPoint(f.x0 + p.x * s, f.y0 + (H * f.scale) - p.y * s, 0);
    };
    auto segment = [&](const Vec3& a, const Vec3& b) {
      const auto pa = project(camera, a), pb = project(camera, b);
      if (!pa || !pb) return;
      const vtkIdType ids[2] = {to_window(*pa), to_window(*pb)};
      lines->InsertNextCell(2, ids);
    };
    const Light& l = d.lights[chosen].light;
    if (const auto at = project(camera, l.position)) {
      const vtkIdType id = to_window(*at);
      verts->InsertNextCell(1, &id);
    }
    const Scene& scene = session.live().scene();
    Vec3 centre(0.0);
    for (const Vertex& v : scene.vertices) centre += v.position;
    if (!scene.vertices.empty()) centre /= double(scene.vertices.size());
    const double size = std::max(0.5 * glm::length(l.position - camera.position), 1e-6);
    for (int k = 0; k < 3; ++k) {  // a small cross, a fiftieth of the distance each way
      Vec3 e(0.0);
      e[k] = size / 25;
      segment(l.position - e, l.position + e);
    }
    if (l.type != LightType::omni && glm::length(l.direction) > 0) {
      const Vec3 axis = glm::normalize(l.direction);
      const Vec3 side =
          glm::normalize(glm::cross(axis, std::abs(axis.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0)));
      const Vec3 other = glm::cross(axis, side);
      // As far along the axis as the scene's centre, so the circle lies about where the light
      // falls; at least a tenth of the distance to the eye, for a spot aimed away from it all.
      const double along = std::max(glm::dot(centre - l.position, axis), 0.2 * size);
      const double radius = along * std::tan(std::min(l.cone, 89.0 * std::numbers::pi / 180));
      auto rim = [&](double a) {
        return l.position + along * axis + radius * (std::cos(a) * side + std::sin(a) * other);
      };
      for (int i = 0; i < kCircleSegments; ++i) {
        const double a = 2 * std::numbers::pi * i / kCircleSegments;
        segment(rim(a), rim(a + 2 * std::numbers::pi / kCircleSegments));
      }
      for (int i = 0; i < 4; ++i) segment(l.position, rim(i * std::numbers::pi / 2));
    }
  }
  light_lines->SetPoints(points);
  light_lines->SetLines(lines);
  light_lines->SetVerts(verts);
  light_lines->Modified();
}

}  // namespace raystep::inspect
