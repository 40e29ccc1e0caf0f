// A texture file is checked before its pixels are read: a header that claims
// more than the limit or more than the file can hold, a file that is no image, a FIFO, a
// 2 GB sparse file. And a lookup with a non-finite texture coordinate stays inside the image.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/error.hpp"
#include "core/image.hpp"
#include "core/transfer_curve.hpp"
#include "scene/limits.hpp"
#include "shading/texture.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

// ---- A PNG made of its header alone: the file's claims without the pixels ---------------

uint32_t crc32(const std::string& bytes) {
  uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string big_endian(uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }

std::string chunk(const std::string& type, const std::string& data) {
  return big_endian(uint32_t(data.size())) + type + data + big_endian(crc32(type + data));
}

// The PNG signature, an IHDR claiming width x height (RGB at `bits` a channel), an empty IDAT
// and IEND: 57 bytes.
std::string png_header_only(uint32_t width, uint32_t height, char bits) {
  const std::string ihdr = big_endian(width) + big_endian(height) + std::string{bits, 2, 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", "") +
         chunk("IEND", "");
}

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = test::output_dir("texture_input_" + name) + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

InputError read_error(const std::string& path) {
  try {
    read_image(path, limits::kMaxTextureSide, limits::kMaxTextureBytes);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " was read";
  return InputError(path, "", "", "");
}

TEST(texture_input, a_header_claiming_more_than_the_byte_limit_is_refused_before_reading) {
  // 16384 x 16384 x 3 channels x 16 bits = 1.6 GB, in 57 bytes.
  const std::string png = png_header_only(16384, 16384, 16);
  ASSERT_EQ(png.size(), 57u);
  const InputError e = read_error(write_file("liar.png", png));
  EXPECT_NE(e.expected().find("at most 1 GiB of pixels"), std::string::npos) << e.what();
}

TEST(texture_input, a_header_claiming_more_than_the_file_can_hold_is_refused) {
  // 8000 x 8000 RGB at 8 bits is 192 MB, within the limit, but deflate cannot unpack 57
  // bytes to more than about 59 kB.
  const InputError e = read_error(write_file("small-liar.png", png_header_only(8000, 8000, 8)));
  EXPECT_EQ(e.place(), "the header");
  EXPECT_NE(e.expected().find("can hold"), std::string::npos) << e.what();
}

TEST(texture_input, the_reader_is_chosen_by_the_first_bytes) {
  // Zeros named .png: no reader is tried at all, and the message shows the bytes.
  const InputError zeros = read_error(write_file("zeros.png", std::string(1000, '\0')));
  EXPECT_NE(zeros.found().find("first bytes 00 00"), std::string::npos) << zeros.what();
  // A real PNG named .jpg is still read, as the PNG it is.
  const std::string dir = test::output_dir("texture_input_named");
  write_image(dir + "/real.png", Image(4, 2, Color(0.5)));
  std::filesystem::rename(dir + "/real.png", dir + "/real.jpg");
  const Image image = read_image(dir + "/real.jpg");
  EXPECT_EQ(image.width(), 4);
  EXPECT_EQ(image.height(), 2);
}

TEST(texture_input, grey_images_are_copied_to_all_three_channels) {
  const std::string dir = test::output_dir("texture_input_grey");
  Image grey(3, 3, Color(0.25, 0.5, 0.75));
  write_image(dir + "/rgb.exr", grey);
  const Image back = read_image(dir + "/rgb.exr");
  EXPECT_FLOAT_EQ(back.at(2, 2).b, 0.75f);
  // A one-channel PNG, written by hand: 1 x 1 grey at 8 bits, value 255.
  const std::string ihdr = big_endian(1) + big_endian(1) + std::string{8, 0, 0, 0, 0};
  const std::string idat("\x78\x01\x01\x02\x00\xfd\xff\x00\xff\x01\x01\x01\x00",
                         13);  // stored: {0, 255}
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) +
                          chunk("IDAT", idat) + chunk("IEND", "");
  const Image one = read_image(write_file("grey.png", png));
  EXPECT_FLOAT_EQ(one.at(0, 0).r, 1.0f);
  EXPECT_FLOAT_EQ(one.at(0, 0).g, 1.0f);
  EXPECT_FLOAT_EQ(one.at(0, 0).b, 1.0f);
}

// Textures are light once read (docs/images.md): a PNG's codes are decoded by its own tag, and
// one with no tag is sRGB, as every viewer takes it. One grey texel of code 128 of 255, three
// ways: no tag and an sRGB chunk give srgb_decode(128/255) = 0.2158; gAMA 1.0 gives 128/255.
TEST(texture_input, png_codes_are_decoded_to_light_by_their_tag) {
  const std::string ihdr = big_endian(1) + big_endian(1) + std::string{8, 0, 0, 0, 0};
  const std::string idat("\x78\x01\x01\x02\x00\xfd\xff\x00\x80\x00\x82\x00\x81",
                         13);  // stored: {filter 0, 128}, then the Adler-32 of those bytes
  auto png = [&](const std::string& tag) {
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + tag + chunk("IDAT", idat) +
           chunk("IEND", "");
  };
  const double code = 128.0 / 255.0;
  EXPECT_NEAR(read_image(write_file("untagged.png", png(""))).at(0, 0).r, srgb_decode(code), 1e-6);
  EXPECT_NEAR(
      read_image(write_file("srgb.png", png(chunk("sRGB", std::string(1, '\0'))))).at(0, 0).g,
      srgb_decode(code), 1e-6);
  EXPECT_NEAR(
      read_image(write_file("linear.png", png(chunk("gAMA", big_endian(100000))))).at(0, 0).b, code,
      1e-6);
  // The codes themselves, for checking a screenshot's colours.
  EXPECT_NEAR(read_image_codes(write_file("codes.png", png(""))).at(0, 0).r, code, 1e-6);
}

TEST(texture_input, a_fifo_or_a_sparse_file_is_refused_at_once) {
  const std::string dir = test::output_dir("texture_input_special");
  ASSERT_EQ(::mkfifo((dir + "/pipe.png").c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(read_error(dir + "/pipe.png").found().find("a FIFO"), std::string::npos);
  {
    std::ofstream(dir + "/sparse.png") << "";
    std::filesystem::resize_file(dir + "/sparse.png", int64_t{2} << 30);
  }
  EXPECT_NE(read_error(dir + "/sparse.png").expected().find("at most"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

// ---- Lookups with coordinates that are not finite ---------------------------------------

TEST(texture_input, non_finite_uv_stays_inside_the_texture) {
  const std::string dir = test::output_dir("texture_input_uv");
  Image texels(4, 4, Color(0.25));
  texels.set(0, 0, Color(1.0, 0.0, 0.0));
  write_image(dir + "/t.exr", texels);
  Scene scene;
  scene.textures.push_back({dir + "/t.exr", texels});
  const double inf = INFINITY, nan = NAN;
  for (const Vec2 uv :
       {Vec2(inf, 0.5), Vec2(0.5, -inf), Vec2(nan, nan), Vec2(1e300 * 1e300, 0.0)}) {
    SCOPED_TRACE(std::to_string(uv.x) + ", " + std::to_string(uv.y));
    const TextureSampler nearest(scene, TextureFilter::nearest);
    const auto [x, y] = nearest.nearest_texel(0, uv);
    EXPECT_TRUE(x >= 0 && x < 4 && y >= 0 && y < 4);
    const Color c = nearest.sample(0, uv, 0.01);
    EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
    const TextureSampler mipmap(scene, TextureFilter::mipmap);
    for (const double footprint : {0.01, nan, inf}) {
      const Color m = mipmap.sample(0, uv, footprint);
      EXPECT_TRUE(std::isfinite(m.r) && std::isfinite(m.g) && std::isfinite(m.b));
    }
  }
}

// The mipmap filter's pyramid is built from the decoded image the scene holds, never from the
// file again: a PNG named .jpg is sampled as the PNG read_image read, a file changed after
// loading changes nothing, and the texels are light.
TEST(texture_input, the_mipmap_filter_samples_the_decoded_image_not_the_file) {
  const std::string dir = test::output_dir("texture_input_misnamed");
  write_image(dir + "/t.png", Image(4, 4, Color(0.5)));
  std::filesystem::copy_file(dir + "/t.png", dir + "/t.jpg");
  Scene scene;
  scene.textures.push_back({dir + "/t.jpg", read_image(dir + "/t.jpg")});
  write_image(dir + "/t.jpg", Image(4, 4, Color(1.0)));  // changed after the scene was loaded
  const TextureSampler mipmap(scene, TextureFilter::mipmap);
  const TextureSampler nearest(scene, TextureFilter::nearest);
  for (const double footprint : {0.0, 0.3, 1.0}) {
    const Color m = mipmap.sample(0, Vec2(0.4, 0.6), footprint);
    // Light 0.5, stored as an sRGB code and decoded again: within half a code.
    EXPECT_NEAR(m.g, 0.5, 0.004) << footprint;
    EXPECT_FLOAT_EQ(m.g, nearest.sample(0, Vec2(0.4, 0.6), footprint).g) << footprint;
  }
}

// Two samplers of two scenes at once (as the inspector and a render may hold): each samples
// its own textures, and one going leaves the other whole.
TEST(texture_input, samplers_of_two_scenes_are_independent) {
  Scene scene;
  scene.textures.push_back({"red", Image(2, 2, Color(1, 0, 0))});
  auto first = std::make_unique<TextureSampler>(scene, TextureFilter::mipmap);
  Scene other;
  other.textures.push_back({"blue", Image(2, 2, Color(0, 0, 1))});
  const TextureSampler second(other, TextureFilter::mipmap);
  EXPECT_FLOAT_EQ(first->sample(0, Vec2(0.5), 0.0).r, 1.0f);
  first.reset();
  EXPECT_FLOAT_EQ(second.sample(0, Vec2(0.5), 0.0).b, 1.0f);
}

}  // namespace
}  // namespace raystep
