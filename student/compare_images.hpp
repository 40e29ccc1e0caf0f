#pragma once
// Your picture against the engine's (scripts/lesson.sh, step 3): how many pixels differ, by how
// much at most, where the worst one is, and a difference image to look at.
#include <string>

#include "core/image.hpp"

namespace raystep::student {

struct PictureDifference {
  bool same_size = true;
  long differing = 0;    // pixels whose largest channel difference is above the tolerance
  double largest = 0.0;  // the largest channel difference (NaN counts as infinite)
  int worst_x = -1, worst_y = -1;
};

PictureDifference compare_pictures(const Image& yours, const Image& engine, double tolerance);

// |yours - engine| per channel, scaled so that `scale_to_white` shows as full white, with the
// pixels over the tolerance marked in red where the difference is too small to see.
Image difference_picture(const Image& yours, const Image& engine, double tolerance);

}  // namespace raystep::student
