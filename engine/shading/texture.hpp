#pragma once
// Lesson 5: textures. A texel is found from the hit's interpolated texture coordinates (u, v);
// u runs left to right, v bottom to top (the OBJ convention), and both repeat outside [0, 1].
//   nearest: the original's rule, the texel whose centre is nearest. Cheap, and at a distance,
//            where one pixel covers many texels, it picks one of them at random: moire.
//   mipmap:  OpenImageIO's TextureSystem with trilinear MIP-mapping: the texture is averaged
//            over the pixel's footprint, the improvement the original wished for.
#include <memory>

#include "scene/scene.hpp"

namespace raystep {

enum class TextureFilter { nearest, mipmap };

class TextureSampler {
 public:
  TextureSampler(const Scene& scene, TextureFilter filter);
  ~TextureSampler();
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
  struct System;
  std::unique_ptr<System> system_;
};

}  // namespace raystep
