#pragma once
// What every triangle test returns for a hit: the distance along the ray and the barycentric
// coordinates of the point, P = (1 - u - v) A + u B + v C.
#include <optional>

namespace raystep {

struct TriangleHit {
  double t = 0.0;
  double u = 0.0, v = 0.0;
};

}  // namespace raystep
