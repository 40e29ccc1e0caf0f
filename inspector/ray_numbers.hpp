#pragma once
// The numbers behind a ray's part in its pixel, worked out from what the tree recorded (no VTK):
// the weight the tracer gave the ray, the distance to its hit, and how much of the pixel's value
// it and the rays below it account for. The .vtp export (export_vtp.hpp) writes them as arrays,
// so that ParaView can answer "which rays make this pixel red?".
#include <vector>

#include "drawing.hpp"

namespace raystep::inspect {

// What t is for a ray with no surface: a miss, a shadow feeler (whose blockers are recorded by
// triangle, not by distance), or a ray cut by --depth or --min-weight before it was traced.
inline constexpr double kNoHitT = -1.0;

struct RayNumbers {
  Color color{0.0};  // the colour the ray returned to its parent (RayResult::color)
  // RayStart::weight as recorded: the product of the Kr or Kt and the attenuations on its way
  // from the eye (1 for a primary ray; a feeler has its surface ray's).
  double weight = 1.0;
  double t = kNoHitT;  // distance from the origin to the hit (SurfaceRecord::t)
  // What the ray's colour, with everything below it, adds to the pixel's value. A primary
  // ray's is its sample's colour over the number of samples.
  Color contribution{0.0};
  // The ray's own part of that, its children's parts taken out: summed over every ray of a
  // pixel it gives the pixel's value, and summed over one generation that generation's share.
  Color own_contribution{0.0};
};

// The numbers of every ray of a sample, by id. `sample_count` is the number of samples of its
// pixel (the pixel is their mean: 1, or 4 with --aa).
std::vector<RayNumbers> ray_numbers(const Sample& sample, int sample_count);

}  // namespace raystep::inspect
