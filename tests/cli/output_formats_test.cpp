// The image format follows the output's extension (OpenImageIO): PNG, EXR, TIFF, JPEG and BMP
// all read back with the same size and, within each format's precision, the same pixels. The
// integer formats hold sRGB codes (docs/images.md), so they are compared as codes.
#include <gtest/gtest.h>

#include "core/image.hpp"
#include "core/transfer_curve.hpp"
#include "support/images.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

TEST(output_formats, every_extension_writes_its_format) {
  const std::string dir = test::output_dir("output_formats");
  const std::string base = test::bin_path("raystep") + " render " +
                           test::source_path("lessons/01-primary-rays/scene.json") +
                           " --width 40 --height 30 --stage shadows -q -o " + dir;
  ASSERT_EQ(test::run_command(base + "/image.exr").exit_code, 0);
  Image exact = read_image(dir + "/image.exr");
  for (float& v : exact.data()) v = static_cast<float>(srgb_encode(v));
  for (const auto& [ext, tolerance] :
       {std::pair{".png", 0.6 / 255}, {".tif", 1e-4}, {".jpg", 0.25}, {".bmp", 0.6 / 255}}) {
    SCOPED_TRACE(ext);
    const auto r = test::run_command(base + "/image" + ext);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Image img = read_image_codes(dir + "/image" + ext);
    EXPECT_EQ(img.width(), 40);
    EXPECT_EQ(img.height(), 30);
    // JPEG is lossy: compare the mean error instead of every pixel.
    const auto d = test::compare_images(img, exact, tolerance, dir + "/difference" + ext + ".png");
    if (std::string(ext) == ".jpg") {
      EXPECT_LT(d.pixels_over, 40 * 30 / 20);
    } else {
      EXPECT_EQ(d.pixels_over, 0) << "largest " << d.largest;
    }
  }
}

}  // namespace
}  // namespace raystep
