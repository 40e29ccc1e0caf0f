#pragma once
// The mipmap filter's texture system (OpenImageIO) reads its texels from the scene's decoded
// images, not from the files again (lesson 5, docs/images.md). Two reasons:
//   * the texels must be light: read_image has undone the file's sRGB curve, and the filter's
//     averages over a pixel's footprint are only right on light (as anti-aliasing's are);
//   * the file read once is the file used: reopening it by name would read whatever the name
//     holds by then, with whichever reader its extension names.
// Each image is lent to the texture system under a made-up name for as long as the sampler
// lives; OpenImageIO builds its MIP levels from it ("automip").
//
// Only shading/texture.cpp includes this header: it brings in OpenImageIO's.
#include <OpenImageIO/imageio.h>

#include <string>

#include "core/image.hpp"

namespace raystep {

// Lends `image` under `name` (which must be unique) until withdraw_decoded_texture(name).
void lend_decoded_texture(const std::string& name, const Image& image);
void withdraw_decoded_texture(const std::string& name);

// The factory OpenImageIO's ImageCache::add_file takes: an ImageInput whose open(name) serves
// the image lent under that name (as 32-bit float RGB, tagged linear), and fails for any other.
OIIO::ImageInput* make_decoded_texture_input();

}  // namespace raystep
