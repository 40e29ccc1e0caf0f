#pragma once
// PNG, read and written by raystep itself through libpng, so that the most common image of a
// course (every lesson's output, the textures) needs no large image library (docs/images.md).
#include <string>

#include "core/image_codec.hpp"
#include "core/input_file.hpp"

namespace raystep {

// Reads the opened PNG `file`: any colour type and depth (palettes and grey of fewer than 8
// bits are expanded, 16 bits kept), interlaced or not. `check` sees the header's claim before
// any pixel memory is allocated. Alpha is multiplied into the light and dropped (as
// OpenImageIO reads it: associated alpha). The curve comes from the file's tags: sRGB chunk,
// gAMA (1.0: light itself), or none (sRGB, what every viewer assumes).
StoredImage read_png(const InputFile& file, const ClaimCheck& check);

// Writes the light `image` to the file `path` as an RGB PNG of 8 or 16 bits: each value
// encoded by the curve `transfer` (code_value, core/image_codec.hpp) and rounded to the nearest
// code, the file tagged with an sRGB chunk (and its gAMA and cHRM) or gAMA 1.0 for linear
// codes. Throws InputError naming `shown_path`.
void write_png(const std::string& path, const Image& image, int bits, Transfer transfer,
               const std::string& shown_path);

}  // namespace raystep
