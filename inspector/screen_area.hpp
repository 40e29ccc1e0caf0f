#pragma once
// Rectangles of the window (no VTK): what the overlays cover, and the largest part they leave
// free, which the view is fitted into. Window pixels, x right and y down from the top-left
// corner, as a screenshot is read.
#include <vector>

namespace raystep::inspect {

struct ScreenRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double area() const { return width() * height(); }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  bool overlaps(const ScreenRect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

// The largest rectangle inside `window` that overlaps none of `covered`. Its sides lie on the
// window's or the covered rectangles' edges, so trying every such combination finds it (a
// handful of overlays make a few hundred candidates). With `aspect` (width / height of what is
// to be drawn in it) the one that shows that largest, else the one of the largest area.
ScreenRect largest_free_rect(const ScreenRect& window, const std::vector<ScreenRect>& covered,
                             double aspect = 0);

}  // namespace raystep::inspect
