#pragma once
// Lesson 1: where one pixel is sampled. Without anti-aliasing, one ray through the pixel's
// centre (x + 0.5, y + 0.5); with it, the original's four rays a quarter pixel from the centre
// in both directions, (x + 0.5 +- 0.25, y + 0.5 +- 0.25), whose colours are averaged (SPEC 2).
#include "core/vec.hpp"

namespace raystep {

// The image points, in pixel units, in the order they are traced and added up.
struct SamplePoints {
  Vec2 points[4];
  int count = 1;
};

SamplePoints pixel_sample_points(int x, int y, bool antialias);

}  // namespace raystep
