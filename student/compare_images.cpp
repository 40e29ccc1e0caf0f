#include "student/compare_images.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace raystep::student {

namespace {
double channel_difference(const Color& a, const Color& b) {
  double d = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::abs(double(a[k]) - double(b[k]));
    d = std::max(d, std::isnan(e) ? std::numeric_limits<double>::infinity() : e);
  }
  return d;
}
}  // namespace

PictureDifference compare_pictures(const Image& yours, const Image& engine, double tolerance) {
  PictureDifference r;
  if (yours.width() != engine.width() || yours.height() != engine.height()) {
    r.same_size = false;
    return r;
  }
  for (int y = 0; y < engine.height(); ++y) {
    for (int x = 0; x < engine.width(); ++x) {
      const double d = channel_difference(yours.at(x, y), engine.at(x, y));
      if (d <= tolerance) continue;
      ++r.differing;
      if (d > r.largest || r.worst_x < 0) {
        r.largest = d;
        r.worst_x = x;
        r.worst_y = y;
      }
    }
  }
  return r;
}

Image difference_picture(const Image& yours, const Image& engine, double tolerance) {
  Image out(engine.width(), engine.height());
  if (yours.width() != engine.width() || yours.height() != engine.height()) return out;
  for (int y = 0; y < engine.height(); ++y) {
    for (int x = 0; x < engine.width(); ++x) {
      const Color a = yours.at(x, y), b = engine.at(x, y);
      const double d = channel_difference(a, b);
      if (d <= tolerance) {
        // Where the pictures agree, a dim grey copy of the engine's, to find one's way.
        const double grey = 0.25 * (b.r + b.g + b.b) / 3.0;
        out.set(x, y, Color(grey));
      } else {
        // Where they differ, red, brighter for larger differences (a difference of 0.25 or more
        // is full red); never too dark to see.
        out.set(x, y, Color(std::clamp(0.35 + 2.6 * d, 0.35, 1.0), 0.0, 0.0));
      }
    }
  }
  return out;
}

}  // namespace raystep::student
