// `raystep-inspect ENGINE.json --compare YOURS.json` end to end, run as a program (no VTK linked
// here). The two trees are one pixel of lesson 4's scene at stage refraction, traced once with
// the Fresnel model and once with `--transparency simple`: the same scene and pixel, a different
// tree (the primary ray's coefficients first, then the rays inside the glass slab).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "support/inspector.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

namespace fs = std::filesystem;
using test::bin_path;
using test::run_command;
using test::shell_quote;
using test::source_path;

// The comparison's orange (inspector/compare_layer.hpp, palette::kCompare).
const Color kCompareColor{1.00, 0.50, 0.00};

using test::display_prefix;
std::string inspect() { return test::inspect_program(); }

struct Trees {
  std::string dir, engine, yours, other_scene;
};

// Traced once per test process, in a folder of the test's own (ctest runs tests in parallel).
const Trees& trees() {
  static const Trees t = [] {
    Trees out;
    out.dir = test::output_dir(std::string("InspectCompareCommand.") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    out.engine = out.dir + "/engine.json";
    out.yours = out.dir + "/yours.json";
    const std::string trace = shell_quote(bin_path("raystep")) + " trace " +
                              shell_quote(source_path("lessons/04-refraction/scene.json")) +
                              " --stage refraction --pixel 230,150 --min-weight 0 ";  // whole trees
    run_command(trace + "-o " + shell_quote(out.engine));
    run_command(trace + "--transparency simple -o " + shell_quote(out.yours));
    out.other_scene = out.dir + "/lesson1.json";
    run_command(shell_quote(bin_path("raystep")) + " trace " +
                shell_quote(source_path("lessons/01-primary-rays/scene.json")) +
                " --pixel 230,150 -o " + shell_quote(out.other_scene));
    return out;
  }();
  return t;
}

struct Dash {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
// The "compare segment SAMPLE ID KIND x0 y0 x1 y1" lines of --print-screen.
std::vector<Dash> compare_segments(const std::string& output) {
  std::vector<Dash> out;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string a, b, kind;
    int sample = 0, id = 0;
    Dash d;
    if (l >> a >> b && a == "compare" && b == "segment" &&
        l >> sample >> id >> kind >> d.x0 >> d.y0 >> d.x1 >> d.y1)
      out.push_back(d);
  }
  return out;
}

bool near_color(const Color& a, const Color& b, double tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

int pixels_of(const Image& image, const Color& c) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) count += near_color(image.at(x, y), c, 0.03);
  return count;
}

// Meshes, spheres and the image off, the legend hidden (key 8): only rays carry colours.
const char* kRaysOnly =
    " --view side --size 960x640 --opacity 0 --spheres none --no-image --press 8 ";

TEST(InspectCompareCommand, ScreenshotHoldsTheComparisonColourAlongTheSecondTree) {
  REQUIRE_INSPECTOR();
  if (display_prefix() == "none") GTEST_SKIP() << "no X display and no xvfb-run";
  const Trees& t = trees();
  ASSERT_TRUE(fs::exists(t.engine) && fs::exists(t.yours)) << t.dir;
  const std::string shot = t.dir + "/compare.png";
  const auto r =
      run_command(display_prefix() + inspect() + " " + shell_quote(t.engine) + " --compare " +
                  shell_quote(t.yours) + " --compare-label student" + kRaysOnly +
                  "--select 2 --print-screen --screenshot " + shell_quote(shot));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The first difference, named with the label: the primary ray's coefficients.
  EXPECT_NE(r.output.find("compared with student"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first differing ray 0 (sample 0): secondary"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("compare first 0 0"), std::string::npos) << r.output;

  const std::vector<Dash> dashes = compare_segments(r.output);
  ASSERT_EQ(dashes.size(), 11u) << r.output;  // every ray of the second tree
  const Image image = read_image_codes(shot);
  ASSERT_EQ(image.width(), 960);
  EXPECT_GE(pixels_of(image, kCompareColor), 30) << "too little orange in " << shot;
  // And the orange is where the second tree's rays are projected.
  int on_segments = 0;
  for (const Dash& d : dashes) {
    bool found = false;
    for (int k = 1; k < 40 && !found; ++k) {
      const double s = k / 40.0;
      const int cx = static_cast<int>(std::lround(d.x0 + s * (d.x1 - d.x0)));
      const int cy = static_cast<int>(std::lround(d.y0 + s * (d.y1 - d.y0)));
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dx = -1; dx <= 1 && !found; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if (x >= 0 && y >= 0 && x < image.width() && y < image.height())
            found = near_color(image.at(x, y), kCompareColor, 0.03);
        }
    }
    on_segments += found;
  }
  EXPECT_GE(on_segments, 3) << "the orange is not along the compared rays in " << shot;

  // Key 0 hides the comparison: then no orange at all, so the colour above was the second tree's.
  const std::string hidden = t.dir + "/compare-hidden.png";
  const auto h = run_command(display_prefix() + inspect() + " " + shell_quote(t.engine) +
                             " --compare " + shell_quote(t.yours) + kRaysOnly +
                             "--press 0 --screenshot " + shell_quote(hidden));
  ASSERT_EQ(h.exit_code, 0) << h.output;
  EXPECT_EQ(pixels_of(read_image_codes(hidden), kCompareColor), 0) << hidden;
}

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// Two accelerators find the same rays by different work: the comparison says which options
// differ, that the physics agree, and where the traversal's counts part.
TEST(InspectCompareCommand, TwoAcceleratorsAgreeRayByRayAndDifferInTheirWork) {
  REQUIRE_INSPECTOR();
  const Trees& t = trees();
  const std::string brute = t.dir + "/brute.json";
  run_command(shell_quote(bin_path("raystep")) + " trace " +
              shell_quote(source_path("lessons/04-refraction/scene.json")) +
              " --stage refraction --pixel 230,150 --min-weight 0 --accel brute -o " +
              shell_quote(brute));
  // --export-vtp alone opens no window: the comparison is printed without a display.
  const auto r = run_command(inspect() + " " + shell_quote(t.engine) + " --label bvh --compare " +
                             shell_quote(brute) + " --compare-label brute --export-vtp " +
                             shell_quote(t.dir + "/vtp-accel"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("accelerator: brute against"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the trees agree, ray by ray"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("found by other work: ray 0 (sample 0), triangles tested"),
            std::string::npos)
      << r.output;
}

TEST(InspectCompareCommand, BadSecondFileExitsTwoNamingItAndThePlace) {
  REQUIRE_INSPECTOR();
  const Trees& t = trees();
  std::ifstream in(t.yours);
  ASSERT_TRUE(in) << t.yours;
  const nlohmann::json good = nlohmann::json::parse(in);
  nlohmann::json version = good, missing = good, other_pixel = good;
  version["version"] = 3;
  missing["pixels"][0]["samples"][0]["rays"][1].erase("direction");
  other_pixel["pixels"][0]["pixel"] = {231, 150};
  struct Case {
    std::string file, expected;
  };
  const std::vector<Case> cases = {
      {write(t.dir + "/version-3.json", version.dump(1)),
       "version-3.json: at /version: expected version 1 or 2"},
      {write(t.dir + "/missing.json", missing.dump(1)),
       "missing.json: at /pixels/0/samples/0/rays/1: expected a member \"direction\""},
      {write(t.dir + "/other-pixel.json", other_pixel.dump(1)),
       "other-pixel.json: at /pixels: expected pixel 230,150"},
      {write(t.dir + "/not-json.json", "{\"format\": \"raystep-ray-tree\",\n  \"version\": [1,"),
       "not-json.json: at line 2"},
      {t.dir + "/absent.json", "absent.json: expected a ray-tree file"},
      {source_path("lessons/01-primary-rays/scene.json"),
       "scene.json: at /format: expected \"raystep-ray-tree\""},
      // A tree of the same pixel in another scene: checked against the first tree's scene.
      {t.other_scene, "lesson1.json: at /triangle_count: expected the"},
  };
  for (const Case& c : cases) {
    // --export-vtp alone opens no window: the errors need no display.
    const auto r =
        run_command(inspect() + " " + shell_quote(t.engine) + " --compare " + shell_quote(c.file) +
                    " --export-vtp " + shell_quote(t.dir + "/vtp"));
    EXPECT_EQ(r.exit_code, 2) << c.file << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << "wants \"" << c.expected << "\"\n"
                                                            << r.output;
    EXPECT_EQ(r.output.find("Segmentation"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace raystep
