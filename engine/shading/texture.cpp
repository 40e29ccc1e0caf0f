#include "shading/texture.hpp"

#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "plugins/plug_ins.hpp"

namespace raystep {

struct TextureSampler::System {
  OIIO::TextureSystem* ts = nullptr;
  std::vector<OIIO::ustring> names;
};

TextureSampler::TextureSampler(const Scene& scene, TextureFilter filter)
    : scene_(scene), filter_(filter), system_(std::make_unique<System>()) {
  if (filter_ == TextureFilter::mipmap && !scene.textures.empty()) {
    // A private texture system: its cache and its MIP levels, built on first use from the
    // plain image files ("automip"), belong to this render.
    system_->ts = OIIO::TextureSystem::create(false);
    system_->ts->attribute("automip", 1);
    // The texture system opens each file again, by its name, with the reader its extension
    // names. Without this it would try every other reader on a file that reader refuses (a
    // PNG named .jpg, or a file changed since read_image checked it), which on some inputs
    // never ends (issue 11). read_image itself picks the reader by the file's first bytes.
    OIIO::attribute("try_all_readers", 0);
    for (const auto& t : scene.textures) {
      system_->names.emplace_back(t.path);
      int readable = 0;
      system_->ts->get_texture_info(system_->names.back(), 0, OIIO::ustring("exists"),
                                    OIIO::TypeInt, &readable);
      if (!readable) {
        const std::string error = system_->ts->geterror();
        throw InputError(t.path, "",
                         "a texture the mipmap filter can open by its extension (OpenImageIO's "
                         "texture system chooses the reader by the name; --texture-filter nearest "
                         "reads any)",
                         "a file the reader of its extension cannot read" +
                             (error.empty() ? std::string() : ": " + excerpt(error, 200)));
      }
    }
  }
}

TextureSampler::~TextureSampler() {
  if (system_->ts) OIIO::TextureSystem::destroy(system_->ts);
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
