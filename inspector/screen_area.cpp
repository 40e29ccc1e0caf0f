#include "screen_area.hpp"

#include <algorithm>

namespace raystep::inspect {

ScreenRect largest_free_rect(const ScreenRect& window, const std::vector<ScreenRect>& covered,
                             double aspect) {
  // How large a drawing of that aspect shows in r: its width, when it fills r.
  auto score = [aspect](const ScreenRect& r) {
    return aspect > 0 ? std::min(r.width(), r.height() * aspect) * 1e6 + r.area() : r.area();
  };
  // Left sides: the window's, or the right side of a covered rectangle; and so on.
  std::vector<double> lefts{window.x0}, rights{window.x1}, tops{window.y0}, bottoms{window.y1};
  for (const ScreenRect& c : covered) {
    lefts.push_back(c.x1);
    rights.push_back(c.x0);
    tops.push_back(c.y1);
    bottoms.push_back(c.y0);
  }
  ScreenRect best{window.x0, window.y0, window.x0, window.y0};
  for (double x0 : lefts) {
    for (double x1 : rights) {
      if (x0 < window.x0 || x1 > window.x1 || x1 - x0 <= 0) continue;
      for (double y0 : tops) {
        for (double y1 : bottoms) {
          if (y0 < window.y0 || y1 > window.y1 || y1 - y0 <= 0) continue;
          const ScreenRect r{x0, y0, x1, y1};
          if (score(r) <= score(best)) continue;
          if (std::none_of(covered.begin(), covered.end(),
                           [&](const ScreenRect& c) { return r.overlaps(c); }))
            best = r;
        }
      }
    }
  }
  return best;
}

}  // namespace raystep::inspect
