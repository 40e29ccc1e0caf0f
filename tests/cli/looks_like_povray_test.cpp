// A PNG from raystep looks like the same scene's PNG from POV-Ray (docs/images.md): both
// write light through the sRGB curve. The scene goes to POV-Ray through raystep-pov-export,
// with the very triangles, camera, lights and materials raystep traces, so what is left is
// the two renderers' small differences (edges, shadow terminators). With the original's
// linear bytes the same comparison is far off: the test tells the two apart.
#include <gtest/gtest.h>

#include <cmath>

#include "core/image.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

// The mean difference of two images' codes, in codes of 255.
double mean_code_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (size_t i = 0; i < a.data().size(); ++i) sum += std::abs(a.data()[i] - b.data()[i]);
  return sum / a.data().size() * 255.0;
}

TEST(looks_like_povray, srgb_pngs_match_povray_and_linear_ones_do_not) {
  for (const char* lesson : {"03-reflection", "06-shadows"}) {
    SCOPED_TRACE(lesson);
    const std::string dir = test::output_dir(std::string("looks_like_povray_") + lesson);
    const std::string scene = test::source_path(std::string("lessons/") + lesson + "/scene.json");
    const std::string size = " --width 160 --height 120 -q";
    auto run = [](const std::string& command) {
      const auto r = test::run_command(command);
      EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.output;
    };
    run(test::bin_path("raystep-pov-export") + " " + scene + " " + dir + "/scene.pov");
    // POV-Ray reads only the current folder by default: run it in the output folder. -D: no
    // display window.
    run("cd " + dir + " && povray -D +Iscene.pov +Opovray.png +W160 +H120 +Q8 -V");
    run(test::bin_path("raystep") + " render " + scene + " -o " + dir + "/srgb.png" + size);
    run(test::bin_path("raystep") + " render " + scene + " -o " + dir + "/linear.png" + size +
        " --output-transform linear");
    const Image povray = read_image_codes(dir + "/povray.png");
    const Image srgb = read_image_codes(dir + "/srgb.png");
    const Image linear = read_image_codes(dir + "/linear.png");
    ASSERT_EQ(povray.data().size(), srgb.data().size());
    // Measured: 0.4 and 0.9 codes on average; the linear bytes are 55-57 codes darker.
    EXPECT_LT(mean_code_difference(srgb, povray), 2.0);
    EXPECT_GT(mean_code_difference(linear, povray), 30.0);
  }
}

}  // namespace
}  // namespace raystep
