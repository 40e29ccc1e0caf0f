#pragma once
// The Portable Float Map: the simplest file of floating-point light. A text header ("PF" for
// RGB, "Pf" for grey, the width and height, and a scale whose sign gives the byte order:
// negative is little-endian), then 32-bit floats, rows from the BOTTOM of the image up.
// raystep reads and writes it itself (docs/images.md).
#include <string>

#include "core/image_codec.hpp"
#include "core/input_file.hpp"

namespace raystep {

// Writes `image` to the file `path` (already created; write_image passes its temporary file),
// little-endian. Throws InputError naming `shown_path` when a write fails.
void write_pfm(const std::string& path, const Image& image, const std::string& shown_path);

// Reads the opened PFM `file` (either byte order; the scale's size is not applied, as
// OpenImageIO does not); `check` sees the header's claim before pixels are allocated.
StoredImage read_pfm(const InputFile& file, const ClaimCheck& check);

}  // namespace raystep
