// The overlays over the view: the panel (top left), the status line (top right), the legend
// (bottom left) and the rendered image (bottom right), each in a corner that keys T, U, L and I
// move it from, and each hidden by its key or --hide. What they cover is measured here, so the
// fit (view_camera.cpp) draws the rays in the part they leave free.
#include <vtkCoordinate.h>
#include <vtkRenderWindow.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "view_impl.hpp"

namespace raystep::inspect {

namespace {

constexpr int kMargin = 10;  // pixels between an overlay and the window's edge

bool at_top(Corner c) { return c == Corner::top_left || c == Corner::top_right; }
bool at_right(Corner c) { return c == Corner::top_right || c == Corner::bottom_right; }

// A text anchored in a corner: its justification points at the corner.
void place_text(vtkTextActor* t, Corner c, int W, int H) {
  vtkTextProperty* p = t->GetTextProperty();
  if (at_right(c))
    p->SetJustificationToRight();
  else
    p->SetJustificationToLeft();
  if (at_top(c))
    p->SetVerticalJustificationToTop();
  else
    p->SetVerticalJustificationToBottom();
  t->SetDisplayPosition(at_right(c) ? W - kMargin : kMargin, at_top(c) ? H - kMargin : kMargin);
}

}  // namespace

std::array<int, 4> InspectorWindow::Impl::image_rect() const {
  const int* size = const_cast<vtkRenderWindow*>(window.Get())->GetSize();
  const int W = size[0], H = size[1];
  const int margin = std::max(6, W / 160);
  int w = std::min(static_cast<int>(0.3 * W), std::max(tree.camera.width, 160));
  int h = static_cast<int>(std::lround(double(w) * tree.camera.height / tree.camera.width));
  if (h > 0.45 * H) {
    h = static_cast<int>(0.45 * H);
    w = static_cast<int>(std::lround(double(h) * tree.camera.width / tree.camera.height));
  }
  // Under the caption when at the top: the caption keeps to the window's side of the image.
  const Corner c = corner[static_cast<int>(Overlay::image)];
  const int caption = at_top(c) ? font_size(0.9) + 8 : 0;
  const int x0 = at_right(c) ? W - margin - w : margin;
  const int y0 = at_top(c) ? H - margin - caption - h : margin;
  return {x0, y0, x0 + w, y0 + h};
}

void InspectorWindow::Impl::layout() {
  const int* size = window->GetSize();
  const int W = size[0], H = size[1];
  const int fs = font_size();
  text->GetTextProperty()->SetFontSize(fs);
  status->GetTextProperty()->SetFontSize(fs);
  help_text->GetTextProperty()->SetFontSize(font_size(1.1));
  caption->GetTextProperty()->SetFontSize(font_size(0.9));
  place_text(text, corner[static_cast<int>(Overlay::panel)], W, H);
  place_text(status, corner[static_cast<int>(Overlay::status)], W, H);
  // The help is a left-aligned block, centred as a whole.
  double box[4] = {0, 0, 0, 0};
  help_text->SetDisplayPosition(0, H / 2);
  help_text->GetBoundingBox(main, box);
  help_text->SetDisplayPosition(std::max(0, static_cast<int>((W - (box[1] - box[0])) / 2)), H / 2);

  const auto r = image_rect();
  panel->SetViewport(double(r[0]) / W, double(r[1]) / H, double(r[2]) / W, double(r[3]) / H);
  const Corner ic = corner[static_cast<int>(Overlay::image)];
  if (at_right(ic))
    caption->GetTextProperty()->SetJustificationToRight();
  else
    caption->GetTextProperty()->SetJustificationToLeft();
  caption->GetTextProperty()->SetVerticalJustificationToBottom();
  caption->SetDisplayPosition(at_right(ic) ? r[2] : r[0], r[3] + 4);

  const Corner lc = corner[static_cast<int>(Overlay::legend)];
  const int lw = std::clamp(W / 5, 200, 300),
            lh = static_cast<int>(legend->GetNumberOfEntries() * fs * 1.45);
  const int lx = at_right(lc) ? W - 8 - lw : 8, ly = at_top(lc) ? H - 8 - lh : 8;
  legend->GetPositionCoordinate()->SetValue(lx, ly);
  legend->GetPosition2Coordinate()->SetValue(lw, lh);
}

bool InspectorWindow::Impl::overlay_on(Overlay o) const {
  switch (o) {
    case Overlay::panel:
      return panel_on;
    case Overlay::status:
      return status_on;
    case Overlay::legend:
      return shown[kLegend] && !legend_labels.empty();
    case Overlay::image:
      return shown[kImage] && image.width() > 0;
  }
  return false;
}

std::optional<ScreenRect> InspectorWindow::Impl::overlay_rect(Overlay o) {
  if (!overlay_on(o)) return std::nullopt;
  const int H = window->GetSize()[1];
  // Display pixels (y up) to window pixels (y down), with the text background's border.
  auto from_display = [H](double x0, double x1, double y0, double y1, double pad) {
    return ScreenRect{x0 - pad, H - y1 - pad, x1 + pad, H - y0 + pad};
  };
  // A text's box, placed where the text is (VTK gives it relative to the text's position).
  auto text_box = [&](vtkTextActor* t, double pad) {
    double box[4] = {0, 0, 0, 0};
    t->GetBoundingBox(main, box);
    int* at = t->GetPositionCoordinate()->GetComputedDisplayValue(main);
    return from_display(at[0] + box[0], at[0] + box[1], at[1] + box[2], at[1] + box[3], pad);
  };
  switch (o) {
    case Overlay::panel:
    case Overlay::status: {
      vtkTextActor* t = o == Overlay::panel ? text.Get() : status.Get();
      if (!t->GetInput() || !*t->GetInput()) return std::nullopt;
      return text_box(t, 3);
    }
    case Overlay::legend: {
      const double* p = legend->GetPositionCoordinate()->GetValue();
      const double* s = legend->GetPosition2Coordinate()->GetValue();
      return from_display(p[0], p[0] + s[0], p[1], p[1] + s[1], 2);
    }
    case Overlay::image: {
      const auto r = image_rect();
      ScreenRect inset = from_display(r[0], r[2], r[1], r[3], 2);
      const ScreenRect c = text_box(caption, 2);
      return ScreenRect{std::min(inset.x0, c.x0), std::min(inset.y0, c.y0),
                        std::max(inset.x1, c.x1), std::max(inset.y1, c.y1)};
    }
  }
  return std::nullopt;
}

ScreenRect InspectorWindow::Impl::free_area(double aspect) {
  const int* size = window->GetSize();
  std::vector<ScreenRect> covered;
  for (const auto& [o, name] : kOverlayNames) {
    if (const auto r = overlay_rect(o)) covered.push_back(*r);
  }
  return largest_free_rect({0, 0, double(size[0]), double(size[1])}, covered, aspect);
}

void InspectorWindow::Impl::show_overlay(Overlay o, bool on) {
  switch (o) {
    case Overlay::panel:
      panel_on = on;
      break;
    case Overlay::status:
      status_on = on;
      break;
    case Overlay::legend:
      shown[kLegend] = on;
      break;
    case Overlay::image:
      shown[kImage] = on && image.width() > 0;
      break;
  }
  fitted_area.reset();  // the free part is another now (r fits the view into it)
  apply_visibility();
}

void InspectorWindow::Impl::move_overlay(Overlay o) {
  Corner& mine = corner[static_cast<int>(o)];
  const Corner next = static_cast<Corner>((static_cast<int>(mine) + 1) % 4);
  for (Corner& other : corner) {
    if (other == next) other = mine;
  }
  mine = next;
  fitted_area.reset();
  layout();
}

}  // namespace raystep::inspect
