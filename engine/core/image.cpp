#include "core/image.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/interrupt.hpp"
#include "core/pfm.hpp"
#include "core/temp_file.hpp"

namespace raystep {

namespace fs = std::filesystem;

Image::Image(int width, int height, Color fill)
    : width_(width), height_(height), rgb_(static_cast<size_t>(width) * height * 3) {
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) set(x, y, fill);
}

Color Image::at(int x, int y) const {
  const size_t i = (static_cast<size_t>(y) * width_ + x) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void Image::set(int x, int y, const Color& c) {
  const size_t i = (static_cast<size_t>(y) * width_ + x) * 3;
  rgb_[i] = static_cast<float>(c.r);
  rgb_[i + 1] = static_cast<float>(c.g);
  rgb_[i + 2] = static_cast<float>(c.b);
}

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}

// The type each channel is stored as: floats for light, otherwise 8 or 16-bit codes.
OIIO::TypeDesc storage_type(const std::string& path, int bits) {
  if (holds_light(path, bits)) return bits == 16 ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
  return bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
}

}  // namespace

std::vector<int> bit_depths(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".exr") return {32, 16};
  if (ext == ".hdr" || ext == ".pfm") return {32};
  if (ext == ".tif" || ext == ".tiff") return {16, 8, 32};
  if (ext == ".png" || ext == ".ppm" || ext == ".pgm" || ext == ".pnm") return {8, 16};
  return {8};
}

std::string bit_depths_words(const std::string& path) {
  const std::vector<int> depths = bit_depths(path);
  std::string out;
  for (size_t i = 0; i < depths.size(); ++i)
    out += (i == 0 ? "" : i + 1 == depths.size() ? " or " : ", ") + std::to_string(depths[i]);
  return out + " bits per channel for a " + lower_extension(path) + " file";
}

bool holds_light(const std::string& path, int bits) {
  const std::string ext = lower_extension(path);
  if (ext == ".exr" || ext == ".hdr" || ext == ".pfm") return true;
  return bits == 32;  // a 32-bit TIFF holds floats
}

bool can_write_image(const std::string& path) {
  if (lower_extension(path) == ".pfm") return true;
  auto out = OIIO::ImageOutput::create(path);
  return out != nullptr;
}

void write_image(const std::string& path, const Image& image, const ImageEncoding& encoding) {
  const std::vector<int> depths = bit_depths(path);
  const int bits = encoding.bits == 0 ? depths.front() : encoding.bits;
  if (std::find(depths.begin(), depths.end(), bits) == depths.end()) {
    throw InputError(path, "", bit_depths_words(path), std::to_string(bits));
  }
  const bool light = holds_light(path, bits);
  if (lower_extension(path) == ".pfm") {
    TempFile temp(path);
    write_pfm(temp.path(), image, path);
    temp.commit();
    return;
  }
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    throw InputError(path, "", "an image file name with an extension OpenImageIO can write",
                     "'" + fs::path(path).extension().string() + "'");
  }
  TempFile temp(path);
  OIIO::ImageSpec spec(image.width(), image.height(), 3, storage_type(path, bits));
  // Integer codes: clamped, encoded by the curve, rounded to the nearest code by OpenImageIO.
  // The tag tells every reader (and read_image) which curve to undo.
  std::vector<float> encoded;
  const float* pixels = image.data().data();
  if (!light) {
    encoded = image.data();
    const bool srgb = encoding.transfer == Transfer::srgb;
    for (float& v : encoded) {
      const double clamped = std::clamp(static_cast<double>(v), 0.0, 1.0);
      v = static_cast<float>(srgb ? srgb_encode(clamped) : clamped);
    }
    pixels = encoded.data();
    spec.attribute("oiio:ColorSpace", srgb ? "sRGB" : "linear");
    if (!srgb) spec.attribute("oiio:Gamma", 1.0f);
  } else {
    spec.attribute("oiio:ColorSpace", "linear");
  }
  if (!out->open(temp.path(), spec)) {
    throw InputError(path, "", "a writable image file", out->geterror());
  }
  const bool written = out->write_image(OIIO::TypeDesc::FLOAT, pixels);
  const bool closed = out->close();
  if (!written || !closed) {
    throw InputError(path, "", "the image to be written completely", out->geterror());
  }
  temp.commit();
}

namespace {

// How an image file is read: the OpenImageIO reader for its format, and at most how many
// bytes of pixels one byte of such a file can unpack to (0: no bound the format promises).
struct ImageFormat {
  const char* reader;
  double max_expansion;
};

// The format of an image file, from its first bytes (its "magic number"). The reader is then
// chosen by name, so OpenImageIO never tries one reader after another on a file that none of
// them knows (given 2 GB of zeros, some of its fallback readers take many minutes). Targa
// has no magic number: only the extension names it.
std::optional<ImageFormat> image_format(const std::string& head, const std::string& path) {
  auto starts = [&](std::string_view magic) { return head.compare(0, magic.size(), magic) == 0; };
  using namespace std::string_view_literals;
  if (starts("\x89PNG\r\n\x1a\n"sv)) return ImageFormat{"png", 1032};  // deflate's best ratio
  if (starts("\xff\xd8\xff"sv)) return ImageFormat{"jpeg", 0};
  if (starts("II*\0"sv) || starts("MM\0*"sv) || starts("II+\0"sv) || starts("MM\0+"sv)) {
    return ImageFormat{"tiff", 0};
  }
  if (starts("\x76\x2f\x31\x01"sv)) return ImageFormat{"openexr", 0};
  if (starts("BM"sv)) return ImageFormat{"bmp", 256};  // run lengths up to 255
  if (starts("#?RADIANCE"sv) || starts("#?RGBE"sv)) return ImageFormat{"hdr", 128};
  if (head.size() >= 2 && head[0] == 'P' && std::strchr("123456fF", head[1]) != nullptr) {
    return ImageFormat{"pnm", 8};  // 1 bit a pixel at most
  }
  if (starts("GIF87a"sv) || starts("GIF89a"sv)) return ImageFormat{"gif", 0};
  if (starts("RIFF"sv) && head.size() >= 12 && head.compare(8, 4, "WEBP") == 0)
    return ImageFormat{"webp", 0};
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext == ".tga" || ext == ".tpic") return ImageFormat{"targa", 128};
  return std::nullopt;
}

std::string hex_bytes(const std::string& bytes) {
  std::string out;
  char buffer[4];
  for (size_t i = 0; i < std::min<size_t>(bytes.size(), 8); ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%02x", i ? " " : "",
                  static_cast<unsigned char>(bytes[i]));
    out += buffer;
  }
  return out.empty() ? "an empty file" : "first bytes " + out;
}

// OpenImageIO's messages name the path it was given, /dev/fd/N: name the user's file instead.
std::string reader_error(std::string message, const InputFile& file) {
  const std::string alias = file.fd_path();
  for (size_t at; (at = message.find(alias)) != std::string::npos;)
    message.replace(at, alias.size(), file.path());
  return message.empty() ? "an error without a message" : message;
}

}  // namespace

namespace {

// The curve a file's codes were encoded with, from OpenImageIO's reading of its tag.
// OpenImageIO calls a tagless PNG "sRGB", and an 8-bit PPM "Rec709" (its primaries); 8-bit
// files without a tag (TIFF, BMP, Targa) are sRGB in practice too: that is what screens show.
// Floating-point formats hold light unless they say otherwise.
struct FileCurve {
  enum Kind { none, srgb, power } kind;
  double exponent = 1.0;  // for `power`: light = code^exponent
};

FileCurve file_curve(const OIIO::ImageSpec& spec) {
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  const float gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
  const bool floats = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                      spec.format.basetype == OIIO::TypeDesc::HALF ||
                      spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  auto is = [&](const char* name) { return OIIO::Strutil::iequals(space, name); };
  if (is("linear") || is("scene_linear") || is("lin_srgb")) return {FileCurve::none};
  if (is("sRGB")) return {FileCurve::srgb};
  if (gamma > 0.0f && (is("GammaCorrected") || OIIO::Strutil::istarts_with(space, "Gamma")))
    return gamma == 1.0f ? FileCurve{FileCurve::none} : FileCurve{FileCurve::power, gamma};
  return floats ? FileCurve{FileCurve::none} : FileCurve{FileCurve::srgb};
}

void decode_to_light(std::vector<float>& rgb, const FileCurve& curve) {
  if (curve.kind == FileCurve::none) return;
  // A byte has 256 codes and a 16-bit channel 65536: a table per code would be exact, but the
  // decode of one image is cheap enough to compute per value.
  for (float& v : rgb) {
    v = static_cast<float>(curve.kind == FileCurve::srgb
                               ? srgb_decode(v)
                               : std::pow(std::clamp(double(v), 0.0, 1.0), curve.exponent));
  }
}

}  // namespace

Image read_image(const std::string& path, int max_side, int64_t max_bytes, PixelValues values) {
  // A file holds its pixels at worst uncompressed, and headers besides.
  const InputFile file(path, "an image file", max_bytes + std::min(max_bytes, int64_t{64} << 20));
  const std::string head = file.head(16);
  const auto format = image_format(head, path);
  if (!format) {
    throw InputError(path, "",
                     "an image file (PNG, JPEG, TIFF, OpenEXR, BMP, HDR, PNM, GIF, WebP, Targa)",
                     hex_bytes(head));
  }
  auto in = OIIO::ImageInput::create(format->reader);
  OIIO::ImageSpec spec;
  // The opened file itself is read (by its /dev/fd name), not whatever `path` names by now.
  if (!in || !in->open(file.fd_path(), spec)) {
    throw InputError(path, "", std::string("an image OpenImageIO can read as ") + format->reader,
                     reader_error(in ? in->geterror() : OIIO::geterror(), file));
  }
  // The header's claims are checked before any pixel memory is allocated: the sides, the
  // bytes the pixels take, and whether a file of this size can hold that many bytes at all.
  if (spec.width < 1 || spec.height < 1 || spec.width > max_side || spec.height > max_side) {
    throw InputError(path, "", "an image of at most " + std::to_string(max_side) + " pixels a side",
                     std::to_string(spec.width) + "x" + std::to_string(spec.height));
  }
  const double bytes = double(spec.width) * spec.height * std::max(spec.depth, 1) *
                       std::max(spec.nchannels, 0) * spec.format.size();
  const std::string claim = std::to_string(spec.width) + "x" + std::to_string(spec.height) + "x" +
                            std::to_string(spec.nchannels) + " channels of " +
                            std::to_string(spec.format.size() * 8) + " bits";
  if (spec.nchannels < 1 || bytes > double(max_bytes)) {
    throw InputError(path, "", "an image of at most " + byte_count_words(max_bytes) + " of pixels",
                     claim + " (" + std::to_string(int64_t(bytes)) + " bytes)");
  }
  if (format->max_expansion > 0 && bytes > format->max_expansion * double(file.size()) + 4096) {
    throw InputError(path, "the header",
                     "an image whose pixels a " + byte_count_words(file.size()) + " " +
                         format->reader + " file can hold",
                     claim);
  }

  // Read straight into the image's RGB floats: the first three channels, or one channel
  // (grey) into every third float, copied to the other two afterwards. A second Ctrl-C is not
  // needed: the reader's progress callback stops it at the first.
  Image image;
  try {
    image = Image(spec.width, spec.height);
  } catch (const std::bad_alloc&) {
    throw InputError(path, "", "an image that fits in memory", claim);
  }
  const int channels = std::min(spec.nchannels, 3) == 3 ? 3 : 1;
  const OIIO::stride_t xstride = 3 * sizeof(float);
  auto stop_on_interrupt = [](void*, float) { return interrupt_requested(); };
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, image.data().data(), xstride,
                      OIIO::AutoStride, OIIO::AutoStride, stop_on_interrupt, nullptr)) {
    if (interrupt_requested()) throw InputError(path, "", "the image to be read", "interrupted");
    throw InputError(path, "", "readable image pixels", reader_error(in->geterror(), file));
  }
  if (channels == 1) {
    auto& rgb = image.data();
    for (size_t i = 0; i < rgb.size(); i += 3) rgb[i + 1] = rgb[i + 2] = rgb[i];
  }
  if (values == PixelValues::light) decode_to_light(image.data(), file_curve(spec));
  return image;
}

}  // namespace raystep
