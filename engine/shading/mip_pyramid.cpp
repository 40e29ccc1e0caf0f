#include "shading/mip_pyramid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace raystep {

namespace {

// Which texels of a side of n texels the texel j of a side of m covers, and by how much: texel j
// spans [j r, (j + 1) r) of the finer side, r = n / m, and texel i weighs the part of [i, i + 1)
// inside it, divided by r, so the weights sum to 1.
std::vector<std::pair<int, double>> box_weights(int n, int m, int j) {
  const double r = double(n) / m, from = j * r, to = (j + 1) * r;
  std::vector<std::pair<int, double>> weights;
  for (int i = static_cast<int>(std::floor(from)); i < n && i < to; ++i) {
    const double overlap = std::min<double>(i + 1, to) - std::max<double>(i, from);
    if (overlap > 0) weights.push_back({i, overlap / r});
  }
  return weights;
}

// x modulo n, in [0, n) for negative x too.
int wrap(int x, int n) { return ((x % n) + n) % n; }

}  // namespace

Image half_size(const Image& finer) {
  const int w = std::max(1, finer.width() / 2), h = std::max(1, finer.height() / 2);
  Image coarser(w, h);
  for (int y = 0; y < h; ++y) {
    const auto rows = box_weights(finer.height(), h, y);
    for (int x = 0; x < w; ++x) {
      Color sum(0.0);
      for (const auto& [i, wx] : box_weights(finer.width(), w, x))
        for (const auto& [k, wy] : rows) sum += finer.at(i, k) * (wx * wy);
      coarser.set(x, y, sum);
    }
  }
  return coarser;
}

double mip_level(double footprint, int width, int height, int levels) {
  const double texels = std::abs(footprint) * std::max(width, height);
  if (!(texels > 1.0)) return 0.0;  // magnified, or a footprint that is not a number
  return std::min(std::log2(texels), double(levels - 1));
}

Color bilinear_wrapped(const Image& image, double s, double t) {
  // Texel x's centre is at s = (x + 0.5) / width: fx is s in texels, measured from centres.
  const double fx = s * image.width() - 0.5, fy = t * image.height() - 0.5;
  const double x0 = std::floor(fx), y0 = std::floor(fy);
  const double ax = fx - x0, ay = fy - y0;
  // Taken modulo the size before the conversion to int, so that no coordinate overflows it.
  const int x = static_cast<int>(x0 - image.width() * std::floor(x0 / image.width()));
  const int y = static_cast<int>(y0 - image.height() * std::floor(y0 / image.height()));
  const int x1 = wrap(x + 1, image.width()), y1 = wrap(y + 1, image.height());
  const int xa = wrap(x, image.width()), ya = wrap(y, image.height());
  return (image.at(xa, ya) * (1 - ax) + image.at(x1, ya) * ax) * (1 - ay) +
         (image.at(xa, y1) * (1 - ax) + image.at(x1, y1) * ax) * ay;
}

MipPyramid::MipPyramid(const Image& texture) : texture_(&texture) {
  coarser_.reserve(32);  // so that `finer` stays valid: at most 31 halvings of an int side
  for (const Image* finer = texture_; finer->width() > 1 || finer->height() > 1;
       finer = &coarser_.back()) {
    coarser_.push_back(half_size(*finer));
  }
}

Color MipPyramid::sample(double s, double t, double footprint) const {
  const double level = mip_level(footprint, texture_->width(), texture_->height(), levels());
  const int below = static_cast<int>(std::floor(level));
  const double blend = level - below;
  const Color fine = bilinear_wrapped(this->level(below), s, t);
  if (blend == 0.0) return fine;
  return fine * (1 - blend) + bilinear_wrapped(this->level(below + 1), s, t) * blend;
}

}  // namespace raystep
