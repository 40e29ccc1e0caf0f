// raystep's image module (engine/core/image_module.hpp): OpenImageIO's readers and writers
// behind a table of plain C functions, loaded by the engine only when a file needs a format
// raystep does not read itself. It links OpenImageIO and nothing of the engine.
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/oiioversion.h>

#include <cstdio>
#include <memory>
#include <string>

#include "core/image_module.hpp"

namespace {

void say(char* error, int size, const std::string& message) {
  if (size > 0) std::snprintf(error, static_cast<size_t>(size), "%s", message.c_str());
}

int bits_of(const OIIO::TypeDesc& type) { return static_cast<int>(type.size() * 8); }

void* open_image(const char* reader, const char* path, RaystepImageHeader* header, char* error,
                 int error_size) {
  // The reader is chosen by name: OpenImageIO never tries one reader after another on a file
  // that none of them knows (given 2 GB of zeros, some of its fallbacks take many minutes).
  auto in = OIIO::ImageInput::create(reader);
  OIIO::ImageSpec spec;
  if (!in || !in->open(path, spec)) {
    say(error, error_size, in ? in->geterror() : OIIO::geterror());
    return nullptr;
  }
  header->width = spec.width;
  header->height = spec.height * std::max(spec.depth, 1);
  header->channels = spec.nchannels;
  header->bits = bits_of(spec.format);
  const auto base = spec.format.basetype;
  header->floats = base == OIIO::TypeDesc::FLOAT || base == OIIO::TypeDesc::HALF ||
                   base == OIIO::TypeDesc::DOUBLE;
  std::snprintf(header->color_space, sizeof header->color_space, "%s",
                spec.get_string_attribute("oiio:ColorSpace").c_str());
  header->gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
  return in.release();
}

int read_image(void* handle, int channels, float* rgb, int (*stop)(void), char* error,
               int error_size) {
  auto* in = static_cast<OIIO::ImageInput*>(handle);
  const OIIO::stride_t xstride = 3 * sizeof(float);
  auto progress = [](void* data, float) { return reinterpret_cast<int (*)(void)>(data)() != 0; };
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, rgb, xstride, OIIO::AutoStride,
                      OIIO::AutoStride, progress, reinterpret_cast<void*>(stop))) {
    say(error, error_size, in->geterror());
    return 0;
  }
  return 1;
}

void close_image(void* handle) {
  auto* in = static_cast<OIIO::ImageInput*>(handle);
  in->close();
  OIIO::ImageInput::destroy(in);
}

int can_write(const char* path) { return OIIO::ImageOutput::create(path) != nullptr; }

int write_image(const char* path, const char* format_path, const float* rgb, int width, int height,
                int storage, const char* color_space, float gamma, char* error, int error_size) {
  auto out = OIIO::ImageOutput::create(format_path);
  if (!out) {
    say(error, error_size, "no OpenImageIO writer for this extension");
    return 0;
  }
  const OIIO::TypeDesc types[] = {OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT16,
                                  OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT};
  OIIO::ImageSpec spec(width, height, 3, types[storage]);
  spec.attribute("oiio:ColorSpace", color_space);
  if (gamma != 0.0f) spec.attribute("oiio:Gamma", gamma);
  if (!out->open(path, spec)) {
    say(error, error_size, out->geterror());
    return 0;
  }
  // Integer codes are rounded to the nearest code by OpenImageIO.
  const bool written = out->write_image(OIIO::TypeDesc::FLOAT, rgb);
  const bool closed = out->close();
  if (!written || !closed) {
    say(error, error_size, out->geterror());
    return 0;
  }
  return 1;
}

const RaystepImageModule kModule = {
    raystep::kImageModuleInterface,
    OIIO_VERSION_STRING,
    open_image,
    read_image,
    close_image,
    can_write,
    write_image,
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const RaystepImageModule* raystep_image_module(
    void) {
  return &kModule;
}
