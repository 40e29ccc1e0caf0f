#pragma once
// Lesson 5: textures. A texel is found from the hit's interpolated texture coordinates (u, v);
// u runs left to right, v bottom to top (the OBJ convention), and both repeat outside [0, 1].
//   nearest: the original's rule, the texel whose centre is nearest. Cheap, and at a distance,
//            where one pixel covers many texels, it picks one of them at random: moire.
//   mipmap:  trilinear MIP-mapping (shading/mip_pyramid.hpp): the texture is averaged over the
//            pixel's footprint, the improvement the original wished for. Its pyramids are
//            built from the scene's decoded images (light), never from the files again.
#include <utility>
#include <vector>

#include "core/named_values.hpp"
#include "scene/scene.hpp"
#include "shading/mip_pyramid.hpp"

namespace raystep {

enum class TextureFilter { nearest, mipmap };

// The names --texture-filter and the ray tree use.
inline constexpr NameTable<TextureFilter, 2> kTextureFilterNames = {{
    {TextureFilter::nearest, "nearest"},
    {TextureFilter::mipmap, "mipmap"},
}};
constexpr const char* texture_filter_name(TextureFilter f) {
  return name_in(kTextureFilterNames, f);
}
inline std::optional<TextureFilter> parse_texture_filter(std::string_view name) {
  return value_in(kTextureFilterNames, name);
}
inline std::vector<std::string> texture_filter_names() { return names_in(kTextureFilterNames); }

// The nearest filter's texel (column, row) for (u, v) in an image of width x height texels:
// the fractional parts of u and v (the texture repeats), v turned upside down (row 0 is the
// top, v = 1), scaled to texels and rounded down, so that the texel whose area holds the point,
// the one whose centre is nearest, is chosen. u = 1 exactly would be column `width`: the last.
std::pair<int, int> nearest_texel_of(int width, int height, const Vec2& uv);

class TextureSampler {
 public:
  // With the mipmap filter, builds every texture's pyramid, once, here.
  TextureSampler(const Scene& scene, TextureFilter filter);
  TextureSampler(const TextureSampler&) = delete;
  TextureSampler& operator=(const TextureSampler&) = delete;

  TextureFilter filter() const { return filter_; }

  // footprint: the width, in texture-coordinate units, that the pixel covers at the hit
  // (used by the mipmap filter to choose the level; ignored by nearest).
  Color sample(int texture, const Vec2& uv, double footprint) const;

  // The texel the nearest filter picks, for the ray tree.
  std::pair<int, int> nearest_texel(int texture, const Vec2& uv) const;

 private:
  const Scene& scene_;
  TextureFilter filter_;
  std::vector<MipPyramid> pyramids_;  // one per texture, for the mipmap filter
};

}  // namespace raystep
