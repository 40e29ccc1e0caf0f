#include "core/pnm_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace raystep {

namespace {

// Reads the text of a PNM file: numbers separated by white space, '#' to the end of a line
// being a comment.
class PnmText {
 public:
  PnmText(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  size_t at() const { return at_; }
  void skip(size_t n) { at_ += n; }

  // The next decimal number, called `what` in the message when there is none.
  long number(const char* what) {
    skip_space();
    long value = 0;
    const size_t start = at_;
    while (at_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[at_]))) {
      value = std::min(value * 10 + (bytes_[at_++] - '0'), 1L << 40);
    }
    if (at_ == start) {
      throw InputError(
          path_, "byte " + std::to_string(at_), std::string("a number: ") + what,
          at_ < bytes_.size() ? "'" + excerpt(bytes_.substr(at_, 8)) + "'" : "the end of the file");
    }
    return value;
  }

  // After the header's last number, exactly one white-space character precedes the pixels.
  void end_of_header() {
    if (at_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[at_]))) {
      throw InputError(path_, "byte " + std::to_string(at_), "white space before the pixels",
                       "none");
    }
    ++at_;
  }

 private:
  void skip_space() {
    while (at_ < bytes_.size()) {
      if (bytes_[at_] == '#') {
        while (at_ < bytes_.size() && bytes_[at_] != '\n') ++at_;
      } else if (std::isspace(static_cast<unsigned char>(bytes_[at_]))) {
        ++at_;
      } else {
        break;
      }
    }
  }

  const std::string& bytes_;
  const std::string& path_;
  size_t at_ = 0;
};

}  // namespace

StoredImage read_pnm(const InputFile& file, const ClaimCheck& check) {
  const std::string bytes = file.read_all();
  const std::string& path = file.path();
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] < '1' || bytes[1] > '6') {
    throw InputError(path, "", "a PNM file (P1 to P6)", "'" + excerpt(bytes.substr(0, 2)) + "'");
  }
  const int kind = bytes[1] - '0';
  const bool text = kind <= 3, bitmap = kind == 1 || kind == 4;
  const int samples = (kind == 3 || kind == 6) ? 3 : 1;
  PnmText in(bytes, path);
  in.skip(2);
  const long width = in.number("the width"), height = in.number("the height");
  const long top = bitmap ? 1 : in.number("the largest code");
  if (top < 1 || top > 65535) {
    throw InputError(path, "the header", "a largest code from 1 to 65535", std::to_string(top));
  }
  if (!text) in.end_of_header();
  HeaderClaim claim;
  claim.width = static_cast<int>(std::min(width, 1L << 30));
  claim.height = static_cast<int>(std::min(height, 1L << 30));
  claim.channels = samples;
  claim.bits = top > 255 ? 16 : 8;
  check(claim);
  StoredImage out{allocate_image(path, claim), {FileCurve::srgb}};

  // One sample, as a code of [0, top]: from the text, a packed bit, a byte or two bytes.
  const size_t bytes_per = claim.bits / 8;
  const size_t bitmap_row = (static_cast<size_t>(width) + 7) / 8;
  const size_t start = in.at();
  auto cut_short = [&]() {
    return InputError(
        path, "", "pixels for " + std::to_string(width) + "x" + std::to_string(height) + " samples",
        "a file cut short");
  };
  auto sample = [&](long x, long y, int c) -> long {
    if (text) return in.number("a pixel's code");
    size_t at;
    if (kind == 4) {
      at = start + y * bitmap_row + x / 8;
      if (at >= bytes.size()) throw cut_short();
      return 1 - ((static_cast<unsigned char>(bytes[at]) >> (7 - x % 8)) & 1);  // 1 is black
    }
    at = start + ((y * width + x) * samples + c) * bytes_per;
    if (at + bytes_per > bytes.size()) throw cut_short();
    const auto byte = [&](size_t i) { return static_cast<unsigned char>(bytes[i]); };
    return bytes_per == 2 ? (byte(at) << 8 | byte(at + 1)) : byte(at);
  };
  for (long y = 0; y < height; ++y) {
    if (interrupt_requested()) throw InputError(path, "", "the image to be read", "interrupted");
    for (long x = 0; x < width; ++x) {
      Color c;
      for (int k = 0; k < samples; ++k) c[k] = std::min(sample(x, y, k), top) / double(top);
      if (samples == 1) c = Color(kind == 1 ? 1.0 - c.r : c.r);  // P1's text 1 is black too
      out.image.set(static_cast<int>(x), static_cast<int>(y), c);
    }
  }
  return out;
}

void write_pnm(const std::string& path, const Image& image, int bits, Transfer transfer,
               const std::string& shown_path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const int top = bits == 16 ? 65535 : 255;
  out << "P6\n" << image.width() << " " << image.height() << "\n" << top << "\n";
  std::string bytes;
  bytes.reserve(image.data().size() * (bits / 8));
  for (const float v : image.data()) {
    const long code = std::lround(std::clamp(double(code_value(v, transfer)), 0.0, 1.0) * top);
    if (bits == 16) bytes += static_cast<char>(code >> 8);
    bytes += static_cast<char>(code & 0xff);
  }
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw InputError(shown_path, "", "the image to be written completely", "a write error");
}

}  // namespace raystep
