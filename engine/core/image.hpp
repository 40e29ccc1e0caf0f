#pragma once
// An image is a grid of linear RGB values, row 0 at the top (docs/camera.md). PNG, PPM and PFM
// files are read and written by raystep itself (core/png_file, core/pnm_file, core/pfm); every
// other format OpenImageIO knows (EXR, TIFF, JPEG, HDR, ...) through its module, loaded only
// when such a file is met (core/image_module.hpp). The format is chosen by the extension.
#include <cstdint>
#include <string>
#include <vector>

#include "core/color.hpp"
#include "core/transfer_curve.hpp"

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

// How a file of integer codes is written (docs/images.md). Floating-point formats (OpenEXR,
// HDR, PFM, 32-bit TIFF) always hold the light itself, and `transfer` does not apply to them.
struct ImageEncoding {
  Transfer transfer = Transfer::srgb;  // sRGB: looks right on any screen; linear: the original
  int bits = 0;                        // bits per channel; 0: the format's usual depth
};

// The bits per channel a file of this extension can hold, its usual depth first: {8, 16} for
// PNG, {16, 8, 32} for TIFF, {32, 16} for OpenEXR (16 is half floats), {32} for HDR and PFM,
// {8} for JPEG and the other 8-bit formats.
std::vector<int> bit_depths(const std::string& path);

// Those depths in words for messages: "8 or 16 bits per channel for a .png file".
std::string bit_depths_words(const std::string& path);

// True when a file of this extension with `bits` per channel holds floating-point light.
bool holds_light(const std::string& path, int bits = 0);

// Writes `image` to `path` in the format of its extension (PNG, EXR, TIFF, JPEG, PFM, ...).
// The pixels go to a temporary file beside `path` that is renamed over it only once complete,
// so a failed or interrupted run never leaves a half-written image. Integer formats clamp to
// [0,1], apply the transfer curve, round to the nearest code and say which curve they used
// (PNG: an sRGB chunk, or gAMA 1.0 for linear). Throws InputError naming the file on failure,
// or on a bit depth the format cannot hold.
void write_image(const std::string& path, const Image& image, const ImageEncoding& encoding = {});

// What read_image returns: the light the file stands for (decoded by its transfer curve, the
// default, for textures and for comparing images), or its code values as they are stored (for
// checking the colours of a screenshot).
enum class PixelValues { light, as_stored };

// Reads an image as RGB (grey is copied to all three channels, alpha dropped). The
// file must be a regular file (core/input_file.hpp); its format is recognised by its first
// bytes (PNG, JPEG, TIFF, OpenEXR, BMP, HDR, PNM, PFM, GIF, WebP; Targa by its extension) and
// read by that format's reader only. Before any pixel memory is allocated, the header is
// checked: each side at most `max_side`, the pixels as stored (width x height x channels x
// bytes per channel) at most `max_bytes`, and, for formats whose compression has a known best
// ratio, no more than a file of its size can hold. Throws InputError naming the file otherwise.
//
// Decoding to light follows the file's own tag: a PNG's gAMA 1.0 or OpenEXR is linear; an
// sRGB chunk, or no tag on an integer format, is sRGB (what every viewer assumes); a gamma g
// (PNG's gAMA) is undone by raising to g.
Image read_image(const std::string& path, int max_side = 1 << 30,
                 int64_t max_bytes = int64_t{1} << 40, PixelValues values = PixelValues::light);

// An image's code values as stored, undecoded, in [0,1]: for checking a screenshot's colours.
inline Image read_image_codes(const std::string& path) {
  return read_image(path, 1 << 30, int64_t{1} << 40, PixelValues::as_stored);
}

// True when raystep (PNG, PPM, PFM) or OpenImageIO has a writer for the extension of `path`.
// Answered without loading OpenImageIO, so that checking `-o` costs nothing.
bool can_write_image(const std::string& path);

}  // namespace raystep
