#include "core/png_file.hpp"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace raystep {

namespace {

// libpng reports an error by longjmp to the setjmp of the function that called it. So every
// libpng call that may fail is made from a small function below that holds no C++ object
// with a destructor (a longjmp would skip it); the message is kept in the Png itself.
struct Png {
  png_structp png = nullptr;
  png_infop info = nullptr;
  FILE* file = nullptr;
  bool writing = false;
  char message[256] = "an error without a message";

  ~Png() {
    if (writing) {
      png_destroy_write_struct(&png, info ? &info : nullptr);
    } else {
      png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    }
    if (file) std::fclose(file);
  }
};

void on_error(png_structp png, png_const_charp text) {
  Png* p = static_cast<Png*>(png_get_error_ptr(png));
  std::snprintf(p->message, sizeof p->message, "%s", text);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}  // e.g. a bad CRC in an ancillary chunk

// Reads up to the first pixel and sets the transformations: palettes to RGB, grey of 1, 2 or 4
// bits to 8, a tRNS chunk to alpha. False on error (message in p.message).
bool read_header(Png& p, int* passes) {
  if (setjmp(png_jmpbuf(p.png))) return false;
  png_init_io(p.png, p.file);
  png_read_info(p.png, p.info);
  png_set_expand(p.png);
  *passes = png_set_interlace_handling(p.png);
  png_read_update_info(p.png, p.info);
  return true;
}

enum class RowsRead { all, error, interrupted };

// Reads every row into rows[y], pass after pass for an interlaced file; stops at Ctrl-C.
RowsRead read_rows(Png& p, png_bytep* rows, int height, int passes) {
  if (setjmp(png_jmpbuf(p.png))) return RowsRead::error;
  for (int pass = 0; pass < passes; ++pass) {
    for (int y = 0; y < height; ++y) {
      if (interrupt_requested()) return RowsRead::interrupted;
      png_read_row(p.png, rows[y], nullptr);
    }
  }
  png_read_end(p.png, nullptr);
  return RowsRead::all;
}

// The curve the file's tags name. An sRGB chunk comes with a gAMA of 1/2.2 as well, so it is
// asked first; gAMA holds the file's gamma g times 100000, and light = code^(1/g).
FileCurve tagged_curve(const Png& p) {
  int intent = 0;
  if (png_get_sRGB(p.png, p.info, &intent)) return {FileCurve::srgb};
  png_fixed_point gamma = 0;
  if (png_get_gAMA_fixed(p.png, p.info, &gamma) && gamma > 0) {
    if (gamma == PNG_FP_1) return {FileCurve::none};
    return {FileCurve::power, 100000.0 / gamma};
  }
  return {FileCurve::srgb};
}

// The code whose light is `a` times the light of `code`, under `curve`.
double times_alpha(double code, double a, const FileCurve& curve) {
  switch (curve.kind) {
    case FileCurve::none:
      return code * a;
    case FileCurve::srgb:
      return srgb_encode(srgb_decode(code) * a);
    case FileCurve::power:
      return code * std::pow(a, 1.0 / curve.exponent);
  }
  return code;
}

bool write_rows(Png& p, png_bytep* rows, int width, int height, int bits, bool srgb) {
  if (setjmp(png_jmpbuf(p.png))) return false;
  png_init_io(p.png, p.file);
  png_set_IHDR(p.png, p.info, width, height, bits, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (srgb) {
    png_set_sRGB_gAMA_and_cHRM(p.png, p.info, PNG_sRGB_INTENT_ABSOLUTE);
  } else {
    png_set_gAMA_fixed(p.png, p.info, PNG_FP_1);
  }
  png_write_info(p.png, p.info);
  png_write_image(p.png, rows);
  png_write_end(p.png, p.info);
  return true;
}

}  // namespace

StoredImage read_png(const InputFile& file, const ClaimCheck& check) {
  Png p;
  const int fd = ::dup(file.fd());
  p.file = fd < 0 ? nullptr : ::fdopen(fd, "rb");
  if (p.file == nullptr) {
    if (fd >= 0) ::close(fd);
    throw InputError(file.path(), "", "a readable PNG file", std::strerror(errno));
  }
  std::fseek(p.file, 0, SEEK_SET);
  p.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &p, on_error, on_warning);
  if (p.png) p.info = png_create_info_struct(p.png);
  if (!p.png || !p.info) throw std::bad_alloc();
  // The header's own bound is ours: libpng's default limit (1M a side) would decide first.
  png_set_user_limits(p.png, 0x7fffffff, 0x7fffffff);

  int passes = 1;
  if (!read_header(p, &passes)) {
    throw InputError(file.path(), "", "a PNG file libpng can read", p.message);
  }
  HeaderClaim claim;
  claim.width = static_cast<int>(png_get_image_width(p.png, p.info));
  claim.height = static_cast<int>(png_get_image_height(p.png, p.info));
  claim.channels = png_get_channels(p.png, p.info);
  claim.bits = png_get_bit_depth(p.png, p.info);
  check(claim);

  StoredImage out{allocate_image(file.path(), claim), tagged_curve(p)};
  const size_t row_bytes = png_get_rowbytes(p.png, p.info);
  std::vector<png_byte> bytes;
  std::vector<png_bytep> rows(claim.height);
  try {
    bytes.resize(row_bytes * claim.height);
  } catch (const std::bad_alloc&) {
    throw InputError(file.path(), "", "an image that fits in memory", "a PNG too big");
  }
  for (int y = 0; y < claim.height; ++y) rows[y] = bytes.data() + row_bytes * y;
  const RowsRead read = read_rows(p, rows.data(), claim.height, passes);
  if (read == RowsRead::interrupted) {
    throw InputError(file.path(), "", "the image to be read", "interrupted");
  }
  if (read == RowsRead::error) {
    throw InputError(file.path(), "", "readable image pixels", p.message);
  }

  // Codes to [0,1] floats. 16-bit samples are stored big-endian.
  const int n = claim.channels;
  const bool wide = claim.bits == 16;
  const double top = wide ? 65535.0 : 255.0;
  const bool alpha = n == 2 || n == 4;
  const int colours = n >= 3 ? 3 : 1;
  auto sample = [&](const png_byte* at) { return wide ? (at[0] << 8 | at[1]) : at[0]; };
  std::vector<float>& rgb = out.image.data();
  for (int y = 0; y < claim.height; ++y) {
    const png_byte* at = rows[y];
    for (int x = 0; x < claim.width; ++x, at += n * (wide ? 2 : 1)) {
      float* px = rgb.data() + (static_cast<size_t>(y) * claim.width + x) * 3;
      for (int c = 0; c < 3; ++c) {
        px[c] = float(sample(at + (colours == 3 ? c : 0) * (wide ? 2 : 1)) / top);
      }
      if (alpha) {
        // Associated alpha: the light the pixel holds is its colour's light times its
        // coverage; the code is changed so that decoding it by the file's curve gives that.
        const double a = sample(at + colours * (wide ? 2 : 1)) / top;
        for (int c = 0; c < 3; ++c) px[c] = float(times_alpha(px[c], a, out.curve));
      }
    }
  }
  return out;
}

void write_png(const std::string& path, const Image& image, int bits, Transfer transfer,
               const std::string& shown_path) {
  Png p;
  p.writing = true;
  p.file = std::fopen(path.c_str(), "wb");
  if (p.file == nullptr) {
    throw InputError(shown_path, "", "a writable image file", std::strerror(errno));
  }
  p.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &p, on_error, on_warning);
  if (p.png) p.info = png_create_info_struct(p.png);
  if (!p.png || !p.info) throw std::bad_alloc();

  // The codes, rounded to the nearest of 255 or 65535 steps; 16 bits big-endian.
  const int bytes_per = bits == 16 ? 2 : 1;
  const size_t row_bytes = static_cast<size_t>(image.width()) * 3 * bytes_per;
  std::vector<png_byte> bytes(row_bytes * image.height());
  std::vector<png_bytep> rows(image.height());
  const double top = bits == 16 ? 65535.0 : 255.0;
  const std::vector<float>& v = image.data();
  for (size_t i = 0; i < v.size(); ++i) {
    const long code = std::lround(std::clamp(double(code_value(v[i], transfer)), 0.0, 1.0) * top);
    if (bits == 16) {
      bytes[2 * i] = png_byte(code >> 8);
      bytes[2 * i + 1] = png_byte(code & 0xff);
    } else {
      bytes[i] = png_byte(code);
    }
  }
  for (int y = 0; y < image.height(); ++y) rows[y] = bytes.data() + row_bytes * y;
  const bool written =
      write_rows(p, rows.data(), image.width(), image.height(), bits, transfer == Transfer::srgb);
  const bool closed = std::fclose(p.file) == 0;
  p.file = nullptr;
  if (!written || !closed) {
    throw InputError(shown_path, "", "the image to be written completely",
                     written ? std::strerror(errno) : p.message);
  }
}

}  // namespace raystep
