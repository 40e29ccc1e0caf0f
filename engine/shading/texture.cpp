#include "shading/texture.hpp"

#include <algorithm>
#include <cmath>

#include "plugins/plug_ins.hpp"

namespace raystep {

TextureSampler::TextureSampler(const Scene& scene, TextureFilter filter)
    : scene_(scene), filter_(filter) {
  if (filter_ == TextureFilter::mipmap) {
    pyramids_.reserve(scene.textures.size());
    for (const auto& texture : scene.textures) pyramids_.emplace_back(texture.image);
  }
}

std::pair<int, int> nearest_texel_of(int width, int height, const Vec2& uv) {
  const double s = uv.x - std::floor(uv.x);
  const double t = 1.0 - (uv.y - std::floor(uv.y));  // image row 0 is the top: v = 1
  const int x = std::min(width - 1, static_cast<int>(s * width));
  const int y = std::min(height - 1, static_cast<int>(t * height));
  return {x, y};
}

namespace {
// Texture coordinates are checked when a scene is loaded (finite, within +-1e6), so a
// non-finite one here means a bug upstream, or a plug-in's interpolation gone wrong. One
// comparison a lookup keeps it from becoming a texel index out of the image (a crash with
// nearest) or a NaN pixel (mipmap): such a point gets the texture's corner, (0, 0).
Vec2 finite_or_origin(const Vec2& uv) { return std::isfinite(uv.x + uv.y) ? uv : Vec2(0.0); }
}  // namespace

std::pair<int, int> TextureSampler::nearest_texel(int texture, const Vec2& uv) const {
  const Image& img = scene_.textures[texture].image;
  const auto [x, y] = plugged::nearest_texel(img.width(), img.height(), finite_or_origin(uv));
  // A plug-in's nearest_texel may answer out of the image; the engine must not read there.
  return {std::clamp(x, 0, img.width() - 1), std::clamp(y, 0, img.height() - 1)};
}

Color TextureSampler::sample(int texture, const Vec2& uv, double footprint) const {
  if (filter_ == TextureFilter::nearest) {
    const auto [x, y] = nearest_texel(texture, uv);
    return scene_.textures[texture].image.at(x, y);
  }
  // s left to right, t top to bottom (image row 0 is the top: v = 1).
  const Vec2 st = finite_or_origin(uv);
  const double d = std::isfinite(footprint) ? footprint : 0.0;
  return pyramids_[texture].sample(st.x, 1.0 - st.y, d);
}

}  // namespace raystep
