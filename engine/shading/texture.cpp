#include "shading/texture.hpp"

#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "plugins/plug_ins.hpp"
#include "shading/decoded_texture_input.hpp"

namespace raystep {

// Its destructor also runs when the sampler's constructor throws half way: the texture
// system goes, and every image lent to it is withdrawn.
struct TextureSampler::System {
  OIIO::TextureSystem* ts = nullptr;
  std::vector<OIIO::ustring> names;
  ~System() {
    if (ts) OIIO::TextureSystem::destroy(ts);
    for (const auto& name : names) withdraw_decoded_texture(name.string());
  }
};

TextureSampler::TextureSampler(const Scene& scene, TextureFilter filter)
    : scene_(scene), filter_(filter), system_(std::make_unique<System>()) {
  if (filter_ == TextureFilter::mipmap && !scene.textures.empty()) {
    // A private texture system: its cache and its MIP levels, built on first use ("automip"),
    // belong to this render. It reads the scene's decoded images, lent under names made of
    // this sampler's address and the texture's index (shading/decoded_texture_input.hpp).
    system_->ts = OIIO::TextureSystem::create(false);
    system_->ts->attribute("automip", 1);
    const std::string prefix =
        "raystep-texture-" + std::to_string(reinterpret_cast<uintptr_t>(system_.get())) + "-";
    for (size_t i = 0; i < scene.textures.size(); ++i) {
      system_->names.emplace_back(prefix + std::to_string(i));
      lend_decoded_texture(system_->names.back().string(), scene.textures[i].image);
      if (!system_->ts->imagecache()->add_file(system_->names.back(),
                                               &make_decoded_texture_input)) {
        throw InputError(scene.textures[i].path, "", "a texture the mipmap filter can use",
                         excerpt(system_->ts->geterror(), 200));
      }
    }
  }
}

TextureSampler::~TextureSampler() = default;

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
  if (filter_ == TextureFilter::nearest || system_->ts == nullptr) {
    const auto [x, y] = nearest_texel(texture, uv);
    return scene_.textures[texture].image.at(x, y);
  }
  OIIO::TextureOpt opt;
  opt.swrap = opt.twrap = OIIO::TextureOpt::WrapPeriodic;
  opt.mipmode = OIIO::TextureOpt::MipModeTrilinear;
  opt.interpmode = OIIO::TextureOpt::InterpBilinear;
  const Vec2 st = finite_or_origin(uv);
  const float s = static_cast<float>(st.x), t = static_cast<float>(1.0 - st.y);
  const float d = std::isfinite(footprint) ? static_cast<float>(footprint) : 0.0f;
  float rgb[3] = {0, 0, 0};
  system_->ts->texture(system_->names[texture], opt, s, t, d, 0.0f, 0.0f, d, 3, rgb);
  return {rgb[0], rgb[1], rgb[2]};
}

}  // namespace raystep
