#include "core/image.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>

#include "core/error.hpp"
#include "core/image_codec.hpp"
#include "core/image_module.hpp"
#include "core/input_file.hpp"
#include "core/interrupt.hpp"
#include "core/pfm.hpp"
#include "core/png_file.hpp"
#include "core/pnm_file.hpp"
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

// The formats raystep writes itself; every other goes through OpenImageIO's module.
enum class Writer { png, pnm, pfm, module };

Writer writer_for(const std::string& ext) {
  if (ext == ".png") return Writer::png;
  if (ext == ".ppm" || ext == ".pgm" || ext == ".pnm") return Writer::pnm;
  if (ext == ".pfm") return Writer::pfm;
  return Writer::module;
}

// The extensions OpenImageIO 2.4 (as Debian builds it) has a writer for, besides raystep's own:
// asked of the module by the test image_module.the_writable_extensions_are_openimageios, and
// kept here so that checking `-o` before a render does not load OpenImageIO.
constexpr std::string_view kModuleWritable[] = {
    ".exr",  ".sxr",  ".mxr",  ".tif",   ".tiff", ".tx",   ".env",  ".sm",   ".vsm",
    ".jpg",  ".jpe",  ".jpeg", ".jif",   ".jfif", ".jfi",  ".bmp",  ".dpx",  ".fits",
    ".gif",  ".heic", ".heif", ".heics", ".avif", ".hdr",  ".rgbe", ".ico",  ".iff",
    ".z",    ".jp2",  ".j2k",  ".null",  ".nul",  ".pbm",  ".rla",  ".sgi",  ".rgb",
    ".rgba", ".bw",   ".int",  ".inta",  ".tga",  ".tpic", ".term", ".webp", ".zfile"};

// The storage of each channel: floats for light, otherwise 8 or 16-bit codes.
RaystepStorage storage_type(const std::string& path, int bits) {
  if (holds_light(path, bits)) return bits == 16 ? raystep_half : raystep_float;
  return bits == 16 ? raystep_uint16 : raystep_uint8;
}

int stop_requested() { return interrupt_requested() ? 1 : 0; }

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
  const std::string ext = lower_extension(path);
  if (writer_for(ext) != Writer::module) return true;
  return std::find(std::begin(kModuleWritable), std::end(kModuleWritable), ext) !=
         std::end(kModuleWritable);
}

float code_value(float light, Transfer transfer) {
  const double clamped = std::clamp(static_cast<double>(light), 0.0, 1.0);
  return static_cast<float>(transfer == Transfer::srgb ? srgb_encode(clamped) : clamped);
}

void write_image(const std::string& path, const Image& image, const ImageEncoding& encoding) {
  const std::vector<int> depths = bit_depths(path);
  const int bits = encoding.bits == 0 ? depths.front() : encoding.bits;
  if (std::find(depths.begin(), depths.end(), bits) == depths.end()) {
    throw InputError(path, "", bit_depths_words(path), std::to_string(bits));
  }
  const std::string ext = lower_extension(path);
  const Writer writer = writer_for(ext);
  if (!can_write_image(path)) {
    throw InputError(path, "", "an image file name with an extension raystep can write",
                     "'" + fs::path(path).extension().string() + "'");
  }
  // Integer codes: clamped, encoded by the curve, then rounded to the nearest code by the
  // writer. The file's tag tells every reader (and read_image) which curve to undo.
  const bool light = holds_light(path, bits);
  const bool srgb = encoding.transfer == Transfer::srgb;
  // raystep's own writers encode value by value (code_value); OpenImageIO is handed codes.
  Image encoded;
  if (!light && writer == Writer::module) {
    encoded = image;
    for (float& v : encoded.data()) v = code_value(v, encoding.transfer);
  }
  const Image& pixels = light || writer != Writer::module ? image : encoded;
  // The module is loaded before the temporary file is made: a missing module leaves nothing.
  const RaystepImageModule* module =
      writer == Writer::module ? &image_module("writing " + path + " (a " + ext + " file)")
                               : nullptr;
  TempFile temp(path);
  switch (writer) {
    case Writer::png:
      write_png(temp.path(), pixels, bits, encoding.transfer, path);
      break;
    case Writer::pnm:
      write_pnm(temp.path(), pixels, bits, encoding.transfer, path);
      break;
    case Writer::pfm:
      write_pfm(temp.path(), pixels, path);
      break;
    case Writer::module: {
      char error[512] = "";
      const char* space = light ? "linear" : srgb ? "sRGB" : "linear";
      const float gamma = light || srgb ? 0.0f : 1.0f;
      // The temporary file keeps the extension, which chooses OpenImageIO's writer.
      if (!module->write(temp.path().c_str(), temp.path().c_str(), pixels.data().data(),
                         pixels.width(), pixels.height(), storage_type(path, bits), space, gamma,
                         error, sizeof error)) {
        std::string message = error;
        for (size_t at; (at = message.find(temp.path())) != std::string::npos;)
          message.replace(at, temp.path().size(), path);
        throw InputError(path, "", "the image to be written completely",
                         message.empty() ? "an error without a message" : message);
      }
      break;
    }
  }
  temp.commit();
}

namespace {

// How an image file is read: the OpenImageIO reader for its format, and at most how many
// bytes of pixels one byte of such a file can unpack to (0: no bound the format promises).
enum class Codec { png, pnm, pfm, module };
struct ImageFormat {
  const char* reader;
  double max_expansion;
  Codec codec = Codec::module;
};

// The format of an image file, from its first bytes (its "magic number"). The reader is then
// chosen by name, so OpenImageIO never tries one reader after another on a file that none of
// them knows (given 2 GB of zeros, some of its fallback readers take many minutes). Targa
// has no magic number: only the extension names it.
std::optional<ImageFormat> image_format(const std::string& head, const std::string& path) {
  auto starts = [&](std::string_view magic) { return head.compare(0, magic.size(), magic) == 0; };
  using namespace std::string_view_literals;
  if (starts("\x89PNG\r\n\x1a\n"sv))
    return ImageFormat{"png", 1032, Codec::png};  // deflate's best ratio
  if (starts("\xff\xd8\xff"sv)) return ImageFormat{"jpeg", 0};
  if (starts("II*\0"sv) || starts("MM\0*"sv) || starts("II+\0"sv) || starts("MM\0+"sv)) {
    return ImageFormat{"tiff", 0};
  }
  if (starts("\x76\x2f\x31\x01"sv)) return ImageFormat{"openexr", 0};
  if (starts("BM"sv)) return ImageFormat{"bmp", 256};  // run lengths up to 255
  if (starts("#?RADIANCE"sv) || starts("#?RGBE"sv)) return ImageFormat{"hdr", 128};
  if (starts("PF"sv) || starts("Pf"sv)) return ImageFormat{"pfm", 1, Codec::pfm};
  if (head.size() >= 2 && head[0] == 'P' && std::strchr("123456", head[1]) != nullptr) {
    return ImageFormat{"pnm", 8, Codec::pnm};  // 1 bit a pixel at most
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

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

// The curve a file's codes were encoded with, from OpenImageIO's reading of its tag.
// 8-bit files without a tag (TIFF, BMP, Targa) are sRGB in practice: that is what screens
// show. Floating-point formats hold light unless they say otherwise.
FileCurve file_curve(const RaystepImageHeader& header) {
  const std::string_view space = header.color_space;
  auto is = [&](const char* name) { return iequals(space, name); };
  if (is("linear") || is("scene_linear") || is("lin_srgb")) return {FileCurve::none};
  if (is("sRGB")) return {FileCurve::srgb};
  const bool gamma_named = is("GammaCorrected") || iequals(space.substr(0, 5), "Gamma");
  if (header.gamma > 0.0f && gamma_named) {
    return header.gamma == 1.0f ? FileCurve{FileCurve::none}
                                : FileCurve{FileCurve::power, header.gamma};
  }
  return header.floats ? FileCurve{FileCurve::none} : FileCurve{FileCurve::srgb};
}

// A file in a format raystep does not read itself, read by OpenImageIO through the module.
StoredImage read_with_module(const InputFile& file, const ImageFormat& format,
                             const ClaimCheck& check) {
  const RaystepImageModule& module =
      image_module("reading " + file.path() + " (a " + format.reader + " file)");
  RaystepImageHeader header{};
  char error[512] = "";
  // The opened file itself is read (by its /dev/fd name), not whatever `path` names by now.
  void* handle = module.open(format.reader, file.fd_path().c_str(), &header, error, sizeof error);
  if (handle == nullptr) {
    throw InputError(file.path(), "",
                     std::string("an image OpenImageIO can read as ") + format.reader,
                     reader_error(error, file));
  }
  const std::unique_ptr<void, void (*)(void*)> closing(handle, module.close);
  HeaderClaim claim{header.width, header.height, header.channels, header.bits};
  check(claim);
  StoredImage out{allocate_image(file.path(), claim), file_curve(header)};
  // The first three channels, or one channel (grey) into every third float, copied to the
  // other two afterwards. The reader's progress callback stops it at the first Ctrl-C.
  const int channels = std::min(header.channels, 3) == 3 ? 3 : 1;
  if (!module.read(handle, channels, out.image.data().data(), stop_requested, error,
                   sizeof error)) {
    if (interrupt_requested()) {
      throw InputError(file.path(), "", "the image to be read", "interrupted");
    }
    throw InputError(file.path(), "", "readable image pixels", reader_error(error, file));
  }
  if (channels == 1) {
    auto& rgb = out.image.data();
    for (size_t i = 0; i < rgb.size(); i += 3) rgb[i + 1] = rgb[i + 2] = rgb[i];
  }
  return out;
}

}  // namespace

Image allocate_image(const std::string& path, const HeaderClaim& claim) {
  try {
    return Image(claim.width, claim.height);
  } catch (const std::bad_alloc&) {
    throw InputError(path, "", "an image that fits in memory",
                     std::to_string(claim.width) + "x" + std::to_string(claim.height));
  }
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
  // The header's claims are checked before any pixel memory is allocated: the sides, the
  // bytes the pixels take, and whether a file of this size can hold that many bytes at all.
  const ClaimCheck check = [&](const HeaderClaim& c) {
    if (c.width < 1 || c.height < 1 || c.width > max_side || c.height > max_side) {
      throw InputError(path, "",
                       "an image of at most " + std::to_string(max_side) + " pixels a side",
                       std::to_string(c.width) + "x" + std::to_string(c.height));
    }
    const int bytes_per = std::max(c.bits / 8, 1);
    const double bytes = double(c.width) * c.height * std::max(c.channels, 0) * bytes_per;
    const std::string claim = std::to_string(c.width) + "x" + std::to_string(c.height) + "x" +
                              std::to_string(c.channels) + " channels of " +
                              std::to_string(bytes_per * 8) + " bits";
    if (c.channels < 1 || bytes > double(max_bytes)) {
      throw InputError(path, "",
                       "an image of at most " + byte_count_words(max_bytes) + " of pixels",
                       claim + " (" + std::to_string(int64_t(bytes)) + " bytes)");
    }
    if (format->max_expansion > 0 && bytes > format->max_expansion * double(file.size()) + 4096) {
      throw InputError(path, "the header",
                       "an image whose pixels a " + byte_count_words(file.size()) + " " +
                           format->reader + " file can hold",
                       claim);
    }
  };
  StoredImage stored;
  switch (format->codec) {
    case Codec::png:
      stored = read_png(file, check);
      break;
    case Codec::pnm:
      stored = read_pnm(file, check);
      break;
    case Codec::pfm:
      stored = read_pfm(file, check);
      break;
    case Codec::module:
      stored = read_with_module(file, *format, check);
      break;
  }
  if (values == PixelValues::light) decode_to_light(stored.image.data(), stored.curve);
  return std::move(stored.image);
}

}  // namespace raystep
