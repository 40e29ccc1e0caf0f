// Image files (core/image.hpp): PNG, PPM and PFM are read and written by raystep itself and
// never load OpenImageIO; every other format loads its module on demand (core/image_module.hpp);
// raystep's PNG reader gives what OpenImageIO's gives, value for value; the extensions checked
// before a render without the module are exactly those OpenImageIO writes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "core/image.hpp"
#include "core/image_module.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

Image test_pattern() {
  Image image(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) image.set(x, y, Color(x / 6.0, y / 4.0, (x * y % 5) / 4.0));
  return image;
}

double largest_difference(const Image& a, const Image& b) {
  double largest = 0;
  for (size_t i = 0; i < a.data().size(); ++i)
    largest = std::max(largest, std::abs(double(a.data()[i]) - b.data()[i]));
  return largest;
}

TEST(image_files, png_ppm_and_pfm_round_trip_without_openimageio) {
  // ctest runs each test in a process of its own; run together, an earlier test may have
  // loaded the module already.
  if (image_module_loaded()) GTEST_SKIP() << "the module was loaded by an earlier test";
  const std::string dir = test::output_dir("image_files_native");
  const Image image = test_pattern();
  for (const auto& [name, bits, tolerance] : {std::tuple{"8.png", 8, 0.5 / 255},
                                              {"16.png", 16, 0.5 / 65535},
                                              {"8.ppm", 8, 0.5 / 255},
                                              {"16.ppm", 16, 0.5 / 65535},
                                              {"f.pfm", 32, 0.0}}) {
    SCOPED_TRACE(name);
    write_image(dir + "/" + name, image, {Transfer::srgb, bits});
    const Image back = read_image(dir + "/" + name);
    ASSERT_EQ(back.width(), 7);
    ASSERT_EQ(back.height(), 5);
    // The light comes back within half a code, measured as codes (sRGB-encoded).
    double largest = 0;
    for (size_t i = 0; i < back.data().size(); ++i)
      largest =
          std::max(largest, std::abs(srgb_encode(back.data()[i]) - srgb_encode(image.data()[i])));
    EXPECT_LE(largest, tolerance + 1e-6);
  }
  EXPECT_FALSE(image_module_loaded());
  // A linear PNG says so (gAMA 1.0), and comes back as the same light.
  write_image(dir + "/linear.png", image, {Transfer::linear, 16});
  EXPECT_LE(largest_difference(read_image(dir + "/linear.png"), image), 0.5 / 65535 + 1e-7);
  EXPECT_FALSE(image_module_loaded());
  // An EXR needs OpenImageIO: the module is loaded then, and holds the light exactly.
  write_image(dir + "/light.exr", image);
  EXPECT_TRUE(image_module_loaded());
  EXPECT_EQ(largest_difference(read_image(dir + "/light.exr"), image), 0.0);
}

// The same PNG files read by raystep's reader and by OpenImageIO's, through the module: the
// same codes, and the same curve.
TEST(image_files, the_png_reader_reads_what_openimageio_reads) {
  const std::string dir = test::output_dir("image_files_png_agree");
  write_image(dir + "/srgb8.png", test_pattern());
  write_image(dir + "/linear16.png", test_pattern(), {Transfer::linear, 16});
  const RaystepImageModule& module = image_module("the test");
  for (const std::string& path :
       {dir + "/srgb8.png", dir + "/linear16.png", test::source_path("scenes/textures/checker.png"),
        test::source_path("lessons/05-shading/reference.png")}) {
    SCOPED_TRACE(path);
    const Image ours = read_image_codes(path);
    RaystepImageHeader header{};
    char error[512] = "";
    void* handle = module.open("png", path.c_str(), &header, error, sizeof error);
    ASSERT_NE(handle, nullptr) << error;
    ASSERT_EQ(header.width, ours.width());
    ASSERT_EQ(header.height, ours.height());
    Image theirs(header.width, header.height);
    ASSERT_TRUE(module.read(
        handle, 3, theirs.data().data(), [] { return 0; }, error, sizeof error))
        << error;
    module.close(handle);
    EXPECT_LE(largest_difference(ours, theirs), 1e-6);
  }
}

TEST(image_files, the_extensions_checked_before_a_render_are_those_openimageio_writes) {
  // Every extension OpenImageIO 2.4 knows, as its "extension_list" names them.
  const char* known[] = {
      "exr",  "sxr",  "mxr",  "tif",  "tiff", "tx",  "env",  "sm",   "vsm",  "jpg", "jpe", "jpeg",
      "jif",  "jfif", "jfi",  "bmp",  "dib",  "cin", "dds",  "dcm",  "dpx",  "avi", "mov", "mp4",
      "fits", "gif",  "heic", "heif", "avif", "hdr", "rgbe", "ico",  "iff",  "z",   "jp2", "j2k",
      "j2c",  "vdb",  "png",  "ppm",  "pgm",  "pbm", "pnm",  "pfm",  "psd",  "cr2", "dng", "nef",
      "rla",  "sgi",  "rgb",  "bw",   "pic",  "tga", "tpic", "webp", "zfile"};
  const RaystepImageModule& module = image_module("the test");
  for (const char* ext : known) {
    const std::string path = std::string("image.") + ext;
    if (std::string("png ppm pgm pnm pfm").find(ext) != std::string::npos) {
      EXPECT_TRUE(can_write_image(path)) << path;  // raystep's own writers
      continue;
    }
    EXPECT_EQ(can_write_image(path), module.can_write(path.c_str()) != 0) << path;
  }
  EXPECT_FALSE(can_write_image("image.txt"));
  EXPECT_FALSE(can_write_image("image"));
}

TEST(image_files, a_broken_ppm_or_pfm_names_the_file_and_what_was_expected) {
  const std::string dir = test::output_dir("image_files_broken");
  std::ofstream(dir + "/short.ppm", std::ios::binary) << "P6\n4 4\n255\nabc";
  try {
    read_image(dir + "/short.ppm");
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir + "/short.ppm");
    EXPECT_NE(e.found().find("cut short"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/bad.pfm", std::ios::binary) << "PF\n4 x\n-1.0\n";
  try {
    read_image(dir + "/bad.pfm");
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(e.expected().find("a width and a height"), std::string::npos) << e.what();
    EXPECT_NE(e.found().find("'x'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace raystep
