#pragma once
// Every image format other than PNG, PPM and PFM (OpenEXR, TIFF, JPEG, HDR, BMP, ...) is read
// and written by OpenImageIO. OpenImageIO pulls in some 260 shared libraries, which take half
// a second to load: so it is not linked into raystep but into a module, libraystep_oiio.so
// (oiio_module/), which the engine loads (dlopen) the first time a file needs it. A lesson's
// render to PNG, --help and a bad scene never load it.
//
// The module is found as every module of raystep is (core/loadable_module.hpp), the
// environment variable RAYSTEP_IMAGE_MODULE naming it first.
//
// The module's interface is plain C (a table of functions), so the module and the engine
// share no C++ types; this header is all they share.
#include <cstdint>
#include <string>

extern "C" {

// A file's header, as OpenImageIO reads it.
struct RaystepImageHeader {
  int width, height, channels;
  int bits;              // bits per channel as stored
  int floats;            // 1 when the channels are floating point
  char color_space[64];  // OpenImageIO's oiio:ColorSpace
  float gamma;           // its oiio:Gamma, 0 when absent
};

// How the pixels of a written file are stored.
enum RaystepStorage { raystep_uint8, raystep_uint16, raystep_half, raystep_float };

struct RaystepImageModule {
  int interface_version;        // kImageModuleInterface
  const char* library_version;  // OpenImageIO's, as linked
  // Opens `path` with OpenImageIO's reader named `reader` ("tiff", "openexr", ...) and fills
  // `header`; a handle, or null with the message in `error`.
  void* (*open)(const char* reader, const char* path, RaystepImageHeader* header, char* error,
                int error_size);
  // Reads the first `channels` (1 or 3) channels as floats into `rgb` (three floats a pixel);
  // `stop` is asked now and then, and stops the reading when it answers 1. 1 on success.
  int (*read)(void* handle, int channels, float* rgb, int (*stop)(void), char* error,
              int error_size);
  void (*close)(void* handle);
  // 1 when OpenImageIO has a writer for the extension of `path`.
  int (*can_write)(const char* path);
  // Writes RGB floats (codes in [0,1] for integer storage) to `path` in the format of the
  // extension of `format_path`, stored as `storage`, tagged with `color_space` (and `gamma`
  // when not 0). 1 on success.
  int (*write)(const char* path, const char* format_path, const float* rgb, int width, int height,
               int storage, const char* color_space, float gamma, char* error, int error_size);
};

// The module's one exported symbol.
const RaystepImageModule* raystep_image_module(void);

}  // extern "C"

namespace raystep {

inline constexpr int kImageModuleInterface = 1;

// The module, loaded on first call. Throws std::runtime_error, saying where it looked and
// why each place failed, when it cannot be loaded; `why` names what needed it ("a .exr file").
const RaystepImageModule& image_module(const std::string& why);

// True once the module has been loaded (for the tests: PNG, PPM and PFM never load it).
bool image_module_loaded();

}  // namespace raystep
