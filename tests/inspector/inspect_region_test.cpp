// `raystep-inspect` on a tree of several pixels, run as a program: a region is shown whole, every
// pixel's rays at once, each ray naming its pixel; keys . and , choose the pixels one by one in
// the file's order, a click on a ray chooses its pixel and then selects the ray, w shows the
// chosen pixel alone and the bundle again, Esc goes back to no pixel chosen.
//
// The known tree: lesson 3's mirror scene at 40x30, stage reflection, the 3x2 region 20,10 to
// 22,11 -- six pixels whose rays hit the mirror and bounce, no feelers (no stage shadows), so
// each ray is drawn as exactly one segment.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "support/inspector.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

using test::bin_path;
using test::display_prefix;
using test::run_command;
using test::shell_quote;
using test::source_path;

// What the file holds: its pixels in order, and each one's rays as (sample, id).
struct RegionTree {
  std::string path;
  std::vector<std::string> pixels;  // "X,Y", in the file's order
  std::vector<std::set<std::pair<int, int>>> rays;
  size_t ray_count = 0;
  size_t primary_count = 0;
};

const RegionTree& region_tree() {
  static const RegionTree t = [] {
    RegionTree out;
    // One folder per test process: ctest runs the tests in parallel processes.
    const std::string dir =
        test::output_dir(std::string("InspectRegion.") +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    out.path = dir + "/region.json";
    const auto r = run_command(shell_quote(bin_path("raystep")) + " trace " +
                               shell_quote(source_path("lessons/03-reflection/scene.json")) +
                               " --stage reflection --width 40 --height 30 --region 20,10,22,11 "
                               "-o " +
                               shell_quote(out.path));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(out.path);
    const auto j = nlohmann::json::parse(in);
    for (const auto& p : j.at("pixels")) {
      out.pixels.push_back(std::to_string(p.at("pixel").at(0).get<int>()) + "," +
                           std::to_string(p.at("pixel").at(1).get<int>()));
      std::set<std::pair<int, int>> rays;
      int sample = 0;
      for (const auto& s : p.at("samples")) {
        for (const auto& ray : s.at("rays")) {
          rays.insert({sample, ray.at("id").get<int>()});
          if (ray.at("kind") == "primary") ++out.primary_count;
        }
        ++sample;
      }
      out.ray_count += rays.size();
      out.rays.push_back(rays);
    }
    return out;
  }();
  return t;
}

test::RunResult inspect_run(const std::string& args) {
  return run_command(display_prefix() + test::inspect_program() + " " +
                     shell_quote(region_tree().path) + " --no-image --size 960x600 " + args);
}

// --print-screen's lines: "segment S ID KIND x0 y0 x1 y1 pixel X,Y" in the whole view (without
// the pixel when one pixel is shown alone), "hit S ID x y pixel X,Y", "chosen pixel X,Y".
struct Item {
  int sample = 0, id = 0;
  std::string pixel;  // "" when one pixel is shown alone
  double x = 0, y = 0;
};
struct Screen {
  std::vector<Item> segments, hits;
  std::string chosen;  // "" when no pixel is chosen
};

Screen parse_screen(const std::string& output) {
  Screen s;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    std::string word, kind, pixel_word;
    l >> word;
    Item it;
    if (word == "segment") {
      double x1 = 0, y1 = 0;
      l >> it.sample >> it.id >> kind >> it.x >> it.y >> x1 >> y1 >> pixel_word >> it.pixel;
      s.segments.push_back(it);
    } else if (word == "hit") {
      l >> it.sample >> it.id >> it.x >> it.y >> pixel_word >> it.pixel;
      s.hits.push_back(it);
    } else if (word == "chosen") {
      l >> pixel_word >> s.chosen;
    }
  }
  return s;
}

TEST(InspectRegion, EveryPixelsRaysAreDrawnAtOnceEachNamingItsPixel) {
  REQUIRE_DISPLAY();
  const RegionTree& t = region_tree();
  ASSERT_EQ(t.pixels.size(), 6u);
  ASSERT_GT(t.ray_count, t.pixels.size()) << "the rays should bounce off the mirror";
  const auto r = inspect_run("--print-screen --print-panel");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Screen screen = parse_screen(r.output);
  // One segment per ray of the file, each under its own pixel, none twice.
  EXPECT_EQ(screen.segments.size(), t.ray_count) << r.output;
  std::set<std::tuple<std::string, int, int>> drawn, in_file;
  for (const Item& s : screen.segments) drawn.insert({s.pixel, s.sample, s.id});
  for (size_t p = 0; p < t.pixels.size(); ++p) {
    for (const auto& [sample, id] : t.rays[p]) in_file.insert({t.pixels[p], sample, id});
  }
  EXPECT_EQ(drawn, in_file);
  EXPECT_EQ(screen.chosen, "") << "no pixel is chosen at start";
  // The panel sums the region up.
  EXPECT_NE(r.output.find("6 pixels of "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the region 20,10 to 22,11 (3x2)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(std::to_string(t.ray_count) + " rays"), std::string::npos) << r.output;

  // The kind filter (k: all, then primary) works on the whole bundle.
  const auto primary = inspect_run("--press k --print-screen");
  ASSERT_EQ(primary.exit_code, 0) << primary.output;
  EXPECT_EQ(parse_screen(primary.output).segments.size(), t.primary_count) << primary.output;
  EXPECT_EQ(t.primary_count, t.pixels.size());
}

TEST(InspectRegion, KeysChooseThePixelsOneByOneInTheFilesOrder) {
  REQUIRE_DISPLAY();
  const RegionTree& t = region_tree();
  const size_t n = t.pixels.size();
  // k presses of "." (the second one as Page Down) from nothing chosen: the k-th pixel, and
  // past the last the first again.
  for (size_t k = 1; k <= n + 1; ++k) {
    std::string keys;
    for (size_t i = 0; i < k; ++i) keys += i == 1 ? " --press Next" : " --press period";
    const auto r = inspect_run(keys + " --print-screen --print-panel");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string want = t.pixels[(k - 1) % n];
    EXPECT_EQ(parse_screen(r.output).chosen, want) << k << " presses\n" << r.output;
    // The panel shows the chosen pixel's tree.
    EXPECT_NE(r.output.find("--- panel\npixel " + want + " of "), std::string::npos) << r.output;
  }
  // "," from nothing chosen is the last pixel; "." then "," comes back to the first.
  auto r = inspect_run("--press comma --print-screen");
  EXPECT_EQ(parse_screen(r.output).chosen, t.pixels[n - 1]) << r.output;
  r = inspect_run("--press period --press period --press comma --print-screen");
  EXPECT_EQ(parse_screen(r.output).chosen, t.pixels[0]) << r.output;
}

TEST(InspectRegion, AClickOnARayReportsItsPixelAndChoosesItThenSelectsTheRay) {
  REQUIRE_DISPLAY();
  const auto before = inspect_run("--print-screen");
  ASSERT_EQ(before.exit_code, 0) << before.output;
  const Screen screen = parse_screen(before.output);
  // The hit point farthest from every other pixel's hits: a click on it can only mean it.
  const Item* target = nullptr;
  double best = -1;
  for (const Item& h : screen.hits) {
    double nearest = std::numeric_limits<double>::max();
    for (const Item& o : screen.hits) {
      if (o.pixel != h.pixel) nearest = std::min(nearest, std::hypot(o.x - h.x, o.y - h.y));
    }
    if (nearest > best) {
      best = nearest;
      target = &h;
    }
  }
  ASSERT_NE(target, nullptr) << before.output;
  ASSERT_GT(best, 1.0) << "the hits should lie apart on the screen";
  const std::string at = std::to_string(target->x) + "," + std::to_string(target->y);
  const std::string ray =
      "ray " + std::to_string(target->id) + " (sample " + std::to_string(target->sample) + ")";
  const auto once = inspect_run("--click-at " + at + " --print-screen");
  ASSERT_EQ(once.exit_code, 0) << once.output;
  EXPECT_NE(once.output.find("picked pixel " + target->pixel + " ("), std::string::npos)
      << once.output;
  EXPECT_NE(once.output.find(ray), std::string::npos) << once.output;
  EXPECT_NE(once.output.find("; the pixel chosen"), std::string::npos) << once.output;
  EXPECT_EQ(parse_screen(once.output).chosen, target->pixel) << once.output;
  EXPECT_NE(once.output.find("--- panel\npixel " + target->pixel + " of "), std::string::npos)
      << once.output;
  // A second click on the chosen pixel's ray selects the ray: the panel shows its fields.
  const auto twice = inspect_run("--click-at " + at + " --click-at " + at);
  ASSERT_EQ(twice.exit_code, 0) << twice.output;
  EXPECT_NE(twice.output.find("; the ray selected"), std::string::npos) << twice.output;
  EXPECT_NE(twice.output.find("--- panel\nray " + std::to_string(target->id) + ":"),
            std::string::npos)
      << twice.output;
}

TEST(InspectRegion, KeyWShowsTheChosenPixelAloneAndTheBundleAgain) {
  REQUIRE_DISPLAY();
  const RegionTree& t = region_tree();
  // The second pixel alone: its rays only, drawn as one pixel is (no pixel on the lines).
  auto r = inspect_run("--press period --press period --press w --print-screen");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Screen s = parse_screen(r.output);
  EXPECT_EQ(s.segments.size(), t.rays[1].size()) << r.output;
  for (const Item& it : s.segments) EXPECT_EQ(it.pixel, "") << r.output;
  // w again: the whole bundle, with that pixel still chosen.
  r = inspect_run("--press period --press period --press w --press w --print-screen");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  s = parse_screen(r.output);
  EXPECT_EQ(s.segments.size(), t.ray_count) << r.output;
  EXPECT_EQ(s.chosen, t.pixels[1]) << r.output;
  // Esc: no pixel chosen, the panel sums up the region again.
  r = inspect_run("--press period --press w --press w --press Escape --print-screen --print-panel");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  s = parse_screen(r.output);
  EXPECT_EQ(s.segments.size(), t.ray_count) << r.output;
  EXPECT_EQ(s.chosen, "") << r.output;
  EXPECT_NE(r.output.find("--- panel\n6 pixels of "), std::string::npos) << r.output;
  // --pixel-index chooses a pixel at start.
  r = inspect_run("--pixel-index 3 --print-screen");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  s = parse_screen(r.output);
  EXPECT_EQ(s.segments.size(), t.ray_count) << r.output;
  EXPECT_EQ(s.chosen, t.pixels[3]) << r.output;
}

}  // namespace
}  // namespace raystep
