#include "render/sample_points.hpp"

#include <initializer_list>

namespace raystep {

SamplePoints pixel_sample_points(int x, int y, bool antialias) {
  SamplePoints s;
  if (!antialias) {
    s.points[0] = {x + 0.5, y + 0.5};
    return s;
  }
  // Top row first, left to right in each row: the order the colours are summed in.
  s.count = 0;
  for (double dy : {-0.25, 0.25})
    for (double dx : {-0.25, 0.25}) s.points[s.count++] = {x + 0.5 + dx, y + 0.5 + dy};
  return s;
}

}  // namespace raystep
