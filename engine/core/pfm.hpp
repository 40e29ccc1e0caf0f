#pragma once
// The Portable Float Map: the simplest file of floating-point light. A text header ("PF", the
// width and height, and a scale whose sign gives the byte order: negative is little-endian),
// then three 32-bit floats a pixel, rows from the BOTTOM of the image up. OpenImageIO reads it
// but its writer makes 8-bit PPM of a .pfm name, so raystep writes it itself.
#include <string>

#include "core/image.hpp"

namespace raystep {

// Writes `image` to the file `path` (already created; write_image passes its temporary file),
// little-endian. Throws InputError naming `shown_path` when a write fails.
void write_pfm(const std::string& path, const Image& image, const std::string& shown_path);

}  // namespace raystep
