#include "core/image.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/interrupt.hpp"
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

// Formats that hold real numbers keep the exact float values; the others get 8 or 16 bits.
OIIO::TypeDesc storage_type(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext == ".exr" || ext == ".hdr" || ext == ".pfm") return OIIO::TypeDesc::FLOAT;
  if (ext == ".tif" || ext == ".tiff") return OIIO::TypeDesc::UINT16;
  return OIIO::TypeDesc::UINT8;
}

}  // namespace

bool can_write_image(const std::string& path) {
  auto out = OIIO::ImageOutput::create(path);
  return out != nullptr;
}

void write_image(const std::string& path, const Image& image) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    throw InputError(path, "", "an image file name with an extension OpenImageIO can write",
                     "'" + fs::path(path).extension().string() + "'");
  }
  TempFile temp(path);
  OIIO::ImageSpec spec(image.width(), image.height(), 3, storage_type(path));
  if (!out->open(temp.path(), spec)) {
    throw InputError(path, "", "a writable image file", out->geterror());
  }
  const bool written = out->write_image(OIIO::TypeDesc::FLOAT, image.data().data());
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

Image read_image(const std::string& path, int max_side, int64_t max_bytes) {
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
  return image;
}

}  // namespace raystep
