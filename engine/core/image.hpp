#pragma once
// An image is a grid of linear RGB values, row 0 at the top (docs/camera.md). Files are read
// and written through OpenImageIO, so every format it knows works, chosen by the extension.
#include <cstdint>
#include <string>
#include <vector>

#include "core/color.hpp"

namespace raystep {

class Image {
 public:
  Image() = default;
  Image(int width, int height, Color fill = black());

  int width() const { return width_; }
  int height() const { return height_; }

  Color at(int x, int y) const;
  void set(int x, int y, const Color& c);

  // Interleaved RGB floats, row by row: what the file writers take.
  const std::vector<float>& data() const { return rgb_; }
  std::vector<float>& data() { return rgb_; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<float> rgb_;
};

// Writes `image` to `path` in the format of its extension (PNG, EXR, TIFF, JPEG, ...).
// The pixels go to a temporary file beside `path` that is renamed over it only once complete,
// so a failed or interrupted run never leaves a half-written image. Values are written as they
// are (no gamma curve, like the original); 8-bit formats clamp to [0,1].
// Throws InputError naming the file on failure.
void write_image(const std::string& path, const Image& image);

// Reads an image as linear RGB (grey is copied to all three channels, alpha dropped). The
// file must be a regular file (core/input_file.hpp); its format is recognised by its first
// bytes (PNG, JPEG, TIFF, OpenEXR, BMP, HDR, PNM, GIF, WebP; Targa by its extension) and read
// by that format's reader only. Before any pixel memory is allocated, the header is checked:
// each side at most `max_side`, the pixels as stored (width x height x channels x bytes per
// channel) at most `max_bytes`, and, for formats whose compression has a known best ratio,
// no more than a file of its size can hold. Throws InputError naming the file otherwise.
Image read_image(const std::string& path, int max_side = 1 << 30,
                 int64_t max_bytes = int64_t{1} << 40);

// True when OpenImageIO has a writer for the extension of `path`.
bool can_write_image(const std::string& path);

}  // namespace raystep
