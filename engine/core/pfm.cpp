#include "core/pfm.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace raystep {

void write_pfm(const std::string& path, const Image& image, const std::string& shown_path) {
  static_assert(sizeof(float) == 4);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << "PF\n" << image.width() << " " << image.height() << "\n-1.0\n";
  // One row at a time, bottom row first, each float in little-endian byte order.
  const size_t row_floats = static_cast<size_t>(image.width()) * 3;
  std::string row(row_floats * 4, '\0');
  for (int y = image.height() - 1; y >= 0 && out; --y) {
    const float* from = image.data().data() + static_cast<size_t>(y) * row_floats;
    for (size_t i = 0; i < row_floats; ++i) {
      uint32_t bits;
      std::memcpy(&bits, from + i, 4);
      if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
      std::memcpy(row.data() + 4 * i, &bits, 4);
    }
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
  out.close();
  if (!out) throw InputError(shown_path, "", "the image to be written completely", "a write error");
}

namespace {

// The header's next word (white space separates them), or "" at the end of the file.
std::string next_word(const std::string& bytes, size_t& at) {
  while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
  const size_t start = at;
  while (at < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
  return bytes.substr(start, at - start);
}

}  // namespace

StoredImage read_pfm(const InputFile& file, const ClaimCheck& check) {
  const std::string bytes = file.read_all();
  const std::string& path = file.path();
  size_t at = 0;
  const std::string magic = next_word(bytes, at);
  if (magic != "PF" && magic != "Pf") {
    throw InputError(path, "", "a PFM file (PF or Pf)", "'" + excerpt(magic, 8) + "'");
  }
  const int samples = magic == "PF" ? 3 : 1;
  long side[2] = {0, 0};
  for (long& s : side) {
    const std::string word = next_word(bytes, at);
    char* end = nullptr;
    s = std::strtol(word.c_str(), &end, 10);
    if (word.empty() || *end != '\0' || s < 1) {
      throw InputError(path, "the header", "a width and a height", "'" + excerpt(word) + "'");
    }
  }
  const std::string scale_word = next_word(bytes, at);
  char* end = nullptr;
  const double scale = std::strtod(scale_word.c_str(), &end);
  if (scale_word.empty() || *end != '\0' || !std::isfinite(scale) || scale == 0.0) {
    throw InputError(path, "the header", "a scale (negative: little-endian)",
                     "'" + excerpt(scale_word) + "'");
  }
  ++at;  // the one white-space character before the floats
  HeaderClaim claim;
  claim.width = static_cast<int>(std::min(side[0], 1L << 30));
  claim.height = static_cast<int>(std::min(side[1], 1L << 30));
  claim.channels = samples;
  claim.bits = 32;
  check(claim);
  const size_t need = static_cast<size_t>(claim.width) * claim.height * samples * 4;
  if (at > bytes.size() || bytes.size() - at < need) {
    throw InputError(path, "", std::to_string(need) + " bytes of floats",
                     std::to_string(at > bytes.size() ? 0 : bytes.size() - at));
  }
  StoredImage out{allocate_image(path, claim), {FileCurve::none}};
  const bool swap = (scale < 0) != (std::endian::native == std::endian::little);
  for (int row = 0; row < claim.height; ++row) {
    if (interrupt_requested()) throw InputError(path, "", "the image to be read", "interrupted");
    const int y = claim.height - 1 - row;  // the file's first row is the image's bottom one
    for (int x = 0; x < claim.width; ++x) {
      float v[3];
      for (int c = 0; c < samples; ++c) {
        uint32_t bits;
        std::memcpy(&bits, bytes.data() + at, 4);
        at += 4;
        if (swap) bits = __builtin_bswap32(bits);
        std::memcpy(&v[c], &bits, 4);
      }
      if (samples == 1) v[1] = v[2] = v[0];
      out.image.set(x, y, Color(v[0], v[1], v[2]));
    }
  }
  return out;
}

}  // namespace raystep
