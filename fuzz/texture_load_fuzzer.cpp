// libFuzzer target: a texture file of any content must be loaded or refused with an InputError,
// as the scene loader does it (read_image with the engine's size limit, core/image.hpp), and a
// loaded texture must then be sampled by both filters (shading/texture.hpp) without a crash:
// the nearest filter reads the loaded texels, the mipmap filter builds raystep's own MIP pyramid
// from them (shading/mip_pyramid.hpp) and samples it trilinearly.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>

#include "core/error.hpp"
#include "fuzz_input_file.hpp"
#include "scene/limits.hpp"
#include "scene/scene.hpp"
#include "shading/texture.hpp"

namespace {

// The first byte picks the extension: the formats a student is likely to paint a texture in,
// and a few less common ones. PNG, PPM, PGM and PFM are read by raystep itself; the others by
// OpenImageIO, through the image module the engine loads on first need (core/image_module.hpp).
const char* const kExtensions[] = {".png", ".jpg", ".tif", ".exr", ".hdr", ".bmp",  ".tga", ".ppm",
                                   ".pfm", ".gif", ".psd", ".dds", ".sgi", ".webp", ".ico", ".pgm"};
constexpr size_t kFormats = sizeof kExtensions / sizeof kExtensions[0];

// Texture coordinates of the kinds a mesh gives: inside [0, 1], on its edges, outside (the
// texture repeats) and negative.
const raystep::Vec2 kCoordinates[] = {
    {0.5, 0.5}, {0.0, 0.0}, {1.0, 1.0}, {-0.25, 3.75}, {1e6, -1e6}};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const raystep::fuzz::FuzzInputFile file(data + 1, size - 1, kExtensions[data[0] % kFormats]);
  raystep::Scene scene;
  try {
    scene.textures.push_back(
        {file.path(), raystep::read_image(file.path(), raystep::limits::kMaxTextureSide,
                                          raystep::limits::kMaxTextureBytes)});
  } catch (const raystep::InputError&) {
    return 0;  // the expected answer to a broken file
  }
  for (auto filter : {raystep::TextureFilter::nearest, raystep::TextureFilter::mipmap}) {
    // The mipmap sampler refuses, as a renderer does before its first ray, a file whose
    // extension names a reader that cannot read it (the texture system picks the reader by
    // the name); that refusal is an InputError too, and the nearest filter still runs.
    std::optional<raystep::TextureSampler> made;
    try {
      made.emplace(scene, filter);
    } catch (const raystep::InputError&) {
      continue;
    }
    const raystep::TextureSampler& sampler = *made;
    for (const auto& uv : kCoordinates) {
      (void)sampler.sample(0, uv, 0.01);
      (void)sampler.nearest_texel(0, uv);
    }
  }
  return 0;
}
