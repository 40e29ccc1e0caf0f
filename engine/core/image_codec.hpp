#pragma once
// What every image reader hands back to read_image (core/image.cpp), whichever codec read the
// file: raystep's own (PNG through libpng, core/png_file; PPM, core/pnm_file; PFM, core/pfm) or
// OpenImageIO's, through the module loaded on demand (core/image_module).
#include <functional>

#include "core/image.hpp"

namespace raystep {

// The curve a file's codes were encoded with (docs/images.md): none (the codes are light),
// sRGB, or a power: light = code^exponent.
struct FileCurve {
  enum Kind { none, srgb, power } kind = srgb;
  double exponent = 1.0;
};

// The pixels as stored, as RGB floats (codes divided by their maximum, or the floats of a float
// file; grey copied to the three channels), and the curve that turns them into light.
struct StoredImage {
  Image image;
  FileCurve curve;
};

// What a header claims, checked by read_image before any pixel memory is allocated; the check
// throws InputError when the claim is too big for the limits or for the file.
struct HeaderClaim {
  int width = 0, height = 0, channels = 0, bits = 0;
};
using ClaimCheck = std::function<void(const HeaderClaim&)>;

// Allocates the image a checked claim describes, as an InputError if memory runs out.
Image allocate_image(const std::string& path, const HeaderClaim& claim);

// Turns the file's codes into light, in place.
void decode_to_light(std::vector<float>& rgb, const FileCurve& curve);

// One channel of light as the code value an integer file stores, in [0,1] before rounding:
// clamped, then encoded by the curve. The PNG and PPM writers call it value by value, so that
// no encoded copy of the whole image is made (at 800x600 that copy was 5.8 MB).
float code_value(float light, Transfer transfer);

}  // namespace raystep
