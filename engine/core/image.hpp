#pragma once
// An image is a grid of linear RGB values, row 0 at the top (docs/camera.md). Files are read
// and written through OpenImageIO, so every format it knows works, chosen by the extension.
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

// Reads any image OpenImageIO knows as linear RGB (grey is copied to all three channels,
// alpha dropped). Throws InputError naming the file when it cannot, or when a side is above
// max_side -- checked from the file's header, before any pixel memory is allocated.
Image read_image(const std::string& path, int max_side = 1 << 30);

// True when OpenImageIO has a writer for the extension of `path`.
bool can_write_image(const std::string& path);

}  // namespace raystep
