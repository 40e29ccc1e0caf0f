#pragma once
// The portable anymaps (Netpbm): PBM, PGM and PPM, read and written by raystep itself. A text
// header ("P6", the width, the height, the largest code), then the codes: P1 to P3 in decimal
// text, P4 to P6 in binary (P4 one bit a pixel, 1 is black; P5 and P6 one byte a sample, or
// two, big-endian, when the largest code is above 255). No tag says which curve the codes
// follow: they are sRGB, as every viewer takes them. (PFM, the float map, is core/pfm.)
#include <string>

#include "core/image_codec.hpp"
#include "core/input_file.hpp"

namespace raystep {

// Reads the opened PNM `file`; `check` sees the header's claim before pixels are allocated.
StoredImage read_pnm(const InputFile& file, const ClaimCheck& check);

// Writes the light `image` to `path` as a binary PPM (P6) of 8 or 16 bits: each value encoded
// by the curve `transfer` (code_value, core/image_codec.hpp) and rounded to the nearest code.
// Throws InputError naming `shown_path`.
void write_pnm(const std::string& path, const Image& image, int bits, Transfer transfer,
               const std::string& shown_path);

}  // namespace raystep
