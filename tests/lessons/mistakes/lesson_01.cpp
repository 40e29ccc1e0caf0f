// Lesson 1's classic mistakes.
#include "mistakes.hpp"

namespace {

using namespace raystep;

// The half-pixel offset: aiming at the pixel's corner instead of its centre.
SamplePoints corner_points(int x, int y, bool antialias) {
  SamplePoints s = pixel_sample_points(x, y, antialias);
  for (int k = 0; k < s.count; ++k) s.points[k] -= Vec2(0.5);
  return s;
}

// y not flipped: rows counted upwards, so the world is upside down.
Ray rows_upwards(const Camera& c, double px, double py) {
  const double screen_height = c.screen_width * c.height / c.width;
  const double sx = (px / c.width - 0.5) * c.screen_width;
  const double sy = (py / c.height - 0.5) * screen_height;  // should be 0.5 - py / H
  const Vec3 p = c.position + c.screen_distance * c.forward + sx * c.right() + sy * c.up;
  return {c.position, glm::normalize(p - c.position)};
}

}  // namespace

RAYSTEP_MISTAKE(half_pixel_offset) { p.image_points = corner_points; }
RAYSTEP_MISTAKE(y_not_flipped) { p.primary_ray = rows_upwards; }
