#pragma once
// Lesson 5: MIP-mapping (L. Williams, "Pyramidal Parametrics", SIGGRAPH 1983). Far away, one
// pixel covers many texels, and showing the one under its centre shows a random one of them:
// moire. The average over the pixel's footprint is what the pixel should show, and averaging
// each time is too slow; so the texture is averaged once, in advance, into a pyramid: level 0
// is the texture, each next level half the size of the one before, each of its texels the mean
// (a box filter) of the texels it covers, down to one texel, the mean of them all. A lookup
// picks the level whose texels are as wide as the footprint and reads it bilinearly; between
// two levels it blends them (trilinear filtering), so the picture does not jump where the
// level changes. The levels hold light (read_image has decoded the file), because averages of
// codes are not the codes of averaged light.
#include <vector>

#include "core/image.hpp"

namespace raystep {

// The next level of a pyramid: each side halved, rounded down, but at least 1; each texel the
// mean of the area of `finer` it covers (a side of odd length shares its middle texels).
Image half_size(const Image& finer);

// The level, fractional, for a footprint `footprint` wide (in texture units, 1 = the whole
// texture) on a texture of width x height texels: log2 of the footprint in texels of level 0,
// so that at level k the footprint is about one texel wide; 0 when the footprint is smaller
// than a texel (magnified), at most `levels` - 1.
double mip_level(double footprint, int width, int height, int levels);

// Bilinear interpolation between the four texels whose centres surround (s, t), s from left
// to right and t from top to bottom in texture units, both wrapping: the texture repeats, so
// the texel right of the last column is the first one.
Color bilinear_wrapped(const Image& image, double s, double t);

class MipPyramid {
 public:
  // Builds every level of `texture`, which must outlive the pyramid (it is level 0).
  explicit MipPyramid(const Image& texture);

  int levels() const { return 1 + static_cast<int>(coarser_.size()); }
  const Image& level(int k) const { return k == 0 ? *texture_ : coarser_[k - 1]; }

  // The trilinear lookup at (s, t) for a footprint `footprint` wide (texture units).
  Color sample(double s, double t, double footprint) const;

 private:
  const Image* texture_;
  std::vector<Image> coarser_;  // levels 1, 2, ... down to 1 x 1
};

}  // namespace raystep
