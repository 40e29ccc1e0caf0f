#include "core/pfm.hpp"

#include <bit>
#include <cstring>
#include <fstream>

#include "core/error.hpp"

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

}  // namespace raystep
