#include "core/image.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "core/error.hpp"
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

Image read_image(const std::string& path, int max_side) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "", "an image file", "a directory");
  if (!fs::exists(path, ec)) throw InputError(path, "", "an image file", "no such file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(path, "", "an image OpenImageIO can read", OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width > max_side || spec.height > max_side) {
    throw InputError(path, "", "an image of at most " + std::to_string(max_side) + " pixels a side",
                     std::to_string(spec.width) + "x" + std::to_string(spec.height));
  }
  const int channels = spec.nchannels;
  std::vector<float> pixels(static_cast<size_t>(spec.width) * spec.height * channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data())) {
    throw InputError(path, "", "readable image pixels", in->geterror());
  }
  Image image(spec.width, spec.height);
  for (int y = 0; y < spec.height; ++y) {
    for (int x = 0; x < spec.width; ++x) {
      const float* p = &pixels[(static_cast<size_t>(y) * spec.width + x) * channels];
      const Color c = channels >= 3 ? Color(p[0], p[1], p[2]) : Color(p[0]);
      image.set(x, y, c);
    }
  }
  return image;
}

}  // namespace raystep
