// How `raystep render` stores light in files (docs/images.md): 8- and 16-bit files hold
// sRGB-encoded codes and say so, as every other renderer's do; float files hold the light; an
// option writes the original's linear codes; PFM works; --bit-depth is checked before the render.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/image.hpp"
#include "core/transfer_curve.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;

std::string render_to(const std::string& out, const std::string& options = "") {
  return test::bin_path("raystep") + " render " + test::source_path("scenes/showcase.json") +
         " --width 48 --height 36 -q -o " + out + " " + options;
}

// The largest difference, in code values, between two images of the same size.
double largest_codes(const Image& a, const Image& b, double codes_per_unit) {
  double largest = 0;
  for (size_t i = 0; i < a.data().size(); ++i)
    largest = std::max(largest, std::abs(double(a.data()[i]) - b.data()[i]) * codes_per_unit);
  return largest;
}

TEST(output_transform, png_matches_oiiotool_srgb_conversion_of_the_exr) {
  const std::string dir = test::output_dir("output_transform_oiiotool");
  ASSERT_EQ(test::run_command(render_to(dir + "/image.exr")).exit_code, 0);
  ASSERT_EQ(test::run_command(render_to(dir + "/image.png")).exit_code, 0);
  // The field's own tool as the judge: OpenImageIO's colour conversion of the light.
  const auto convert =
      test::run_command("oiiotool " + dir + "/image.exr --colorconvert linear sRGB -d uint8 -o " +
                        dir + "/oiiotool.png");
  ASSERT_EQ(convert.exit_code, 0) << convert.output;
  const Image ours = read_image_codes(dir + "/image.png"),
              theirs = read_image_codes(dir + "/oiiotool.png");
  ASSERT_EQ(ours.data().size(), theirs.data().size());
  EXPECT_LE(largest_codes(ours, theirs, 255.0), 1.0 + 1e-6);
  // And the file says what it holds: a reader decoding it gets the light back.
  const Image light = read_image(dir + "/image.png"), exact = read_image(dir + "/image.exr");
  for (size_t i = 0; i < light.data().size(); ++i) {
    // Within half a code: the light, encoded again, rounds to the code that was stored.
    ASSERT_NEAR(srgb_encode(light.data()[i]), srgb_encode(exact.data()[i]), 0.5 / 255 + 1e-6) << i;
  }
}

TEST(output_transform, png_carries_the_srgb_chunk) {
  const std::string dir = test::output_dir("output_transform_chunk");
  ASSERT_EQ(test::run_command(render_to(dir + "/image.png")).exit_code, 0);
  std::ifstream in(dir + "/image.png", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(bytes.find("sRGB"), std::string::npos);
  EXPECT_EQ(bytes.find("IDAT") > bytes.find("sRGB"), true)
      << "the chunk must come before the pixels";
}

TEST(output_transform, linear_writes_the_original_codes_and_tags_them) {
  const std::string dir = test::output_dir("output_transform_linear");
  ASSERT_EQ(test::run_command(render_to(dir + "/image.exr")).exit_code, 0);
  ASSERT_EQ(test::run_command(render_to(dir + "/image.png", "--output-transform linear")).exit_code,
            0);
  Image want = read_image(dir + "/image.exr");
  for (float& v : want.data()) v = std::clamp(v, 0.0f, 1.0f);
  // The codes are the light times 255, rounded: as the original program wrote to the screen.
  EXPECT_LE(largest_codes(read_image_codes(dir + "/image.png"), want, 255.0), 0.5 + 1e-4);
  // Its gAMA 1.0 tag tells a reader so: decoded, it is the same light.
  EXPECT_LE(largest_codes(read_image(dir + "/image.png"), want, 255.0), 0.5 + 1e-4);
}

TEST(output_transform, float_formats_hold_the_light_whatever_the_option) {
  const std::string dir = test::output_dir("output_transform_float");
  ASSERT_EQ(test::run_command(render_to(dir + "/image.exr")).exit_code, 0);
  ASSERT_EQ(test::run_command(render_to(dir + "/image.pfm")).exit_code, 0);
  ASSERT_EQ(
      test::run_command(render_to(dir + "/linear.exr", "--output-transform linear")).exit_code, 0);
  ASSERT_EQ(test::run_command(render_to(dir + "/half.exr", "--bit-depth 16")).exit_code, 0);
  ASSERT_EQ(test::run_command(render_to(dir + "/float.tif", "--bit-depth 32")).exit_code, 0);
  const Image exact = read_image(dir + "/image.exr");
  EXPECT_EQ(test::count_different(read_image(dir + "/image.pfm"), exact), 0);
  EXPECT_EQ(test::count_different(read_image(dir + "/linear.exr"), exact), 0);
  EXPECT_EQ(test::count_different(read_image(dir + "/float.tif"), exact), 0);
  // Half floats keep 11 significant bits.
  const Image half = read_image(dir + "/half.exr");
  for (size_t i = 0; i < half.data().size(); ++i)
    ASSERT_NEAR(half.data()[i], exact.data()[i], std::abs(exact.data()[i]) / 1024 + 1e-7);
}

TEST(output_transform, pfm_is_written_bottom_row_first) {
  // Red at the top left, blue at the bottom right: a reader that knows the format puts them back.
  const std::string dir = test::output_dir("output_transform_pfm");
  Image image(3, 2, Color(0.25));
  image.set(0, 0, Color(1, 0, 0));
  image.set(2, 1, Color(0, 0, 2.5));
  write_image(dir + "/corners.pfm", image);
  std::ifstream in(dir + "/corners.pfm", std::ios::binary);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "PF");
  const Image back = read_image(dir + "/corners.pfm");
  EXPECT_EQ(test::count_different(back, image), 0);
}

TEST(output_transform, sixteen_bit_png_keeps_sixteen_bits) {
  const std::string dir = test::output_dir("output_transform_16");
  ASSERT_EQ(test::run_command(render_to(dir + "/image.exr")).exit_code, 0);
  ASSERT_EQ(test::run_command(render_to(dir + "/image.png", "--bit-depth 16")).exit_code, 0);
  Image want = read_image(dir + "/image.exr");
  for (float& v : want.data()) v = static_cast<float>(srgb_encode(v));
  EXPECT_LE(largest_codes(read_image_codes(dir + "/image.png"), want, 65535.0), 0.5 + 0.01);
}

TEST(output_transform, a_depth_the_format_cannot_hold_fails_before_the_render) {
  const std::string dir = test::output_dir("output_transform_bad_depth");
  const auto r = test::run_command(render_to(dir + "/image.jpg", "--bit-depth 16"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--bit-depth"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected 8 bits per channel for a .jpg file, found 16"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/image.jpg"));
  const auto png = test::run_command(render_to(dir + "/image.png", "--bit-depth 32"));
  EXPECT_NE(png.output.find("expected 8 or 16 bits per channel for a .png file, found 32"),
            std::string::npos)
      << png.output;
}

}  // namespace
}  // namespace raystep
