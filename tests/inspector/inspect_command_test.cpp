// `raystep-inspect` end to end, run as a program (this suite links no VTK; the inspector's own
// VTK-linked tests are in inspector/tests/). The window tests need an X display: ctest runs under
// `xvfb-run -a` (scripts/test.sh); run alone without one, each command is wrapped in xvfb-run.
//
// The known tree: the showcase at 200x150, stage hierarchies, pixel 168,90 -- the glass ball,
// whose tree holds primary, reflected, refracted and shadow rays and feelers blocked by glass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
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
using test::output_dir;
using test::run_command;
using test::source_path;

using test::display_prefix;
using test::inspector_built;
std::string sh_quote(const std::string& s) { return test::shell_quote(s); }
std::string inspect() { return test::inspect_program(); }

// The colours of docs/inspector.md (inspector/drawing.cpp, palette::style), as 8-bit values / 255.
const std::map<std::string, Color> kStyleColors = {
    {"primary", {1.00, 0.80, 0.10}},   {"reflected", {0.20, 0.60, 1.00}},
    {"refracted", {0.15, 0.90, 0.35}}, {"shadow", {0.75, 0.45, 1.00}},
    {"blocked", {1.00, 0.15, 0.15}},
};

// The tree and the folder it is in, traced once per test process.
struct Known {
  std::string dir, tree, lesson_tree;
};
const Known& known() {
  static const Known k = [] {
    Known out;
    // One folder per test: ctest runs the tests in parallel processes, each tracing its own.
    out.dir = output_dir(std::string("InspectCommand.") +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    out.tree = out.dir + "/glass.json";
    out.lesson_tree = out.dir + "/lesson1.json";
    // Absolute scene paths, so the inspector finds the scene from any folder.
    run_command(
        sh_quote(bin_path("raystep")) + " trace " + sh_quote(source_path("scenes/showcase.json")) +
        " --stage hierarchies --width 200 --height 150 --pixel 168,90 -o " + sh_quote(out.tree));
    run_command(sh_quote(bin_path("raystep")) + " trace " +
                sh_quote(source_path("lessons/01-primary-rays/scene.json")) +
                " --pixel 100,150 -o " + sh_quote(out.lesson_tree));
    return out;
  }();
  return k;
}

test::RunResult inspect_run(const std::string& args) {
  return run_command(display_prefix() + inspect() + " " + args);
}

struct ScreenSegment {
  int sample = 0, id = 0;
  std::string kind;  // "segment" lines: the ray's kind; "style" lines: how it is drawn
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
struct Screen {
  std::vector<ScreenSegment> segments, styles, hits;  // hits: x0, y0
  std::array<double, 6> image{-1, -1, -1, -1, 0, 0};  // x0 y0 x1 y1 (window, y down), W, H
};

Screen parse_screen(const std::string& output) {
  Screen s;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string word;
    l >> word;
    ScreenSegment seg;
    if (word == "segment" || word == "style") {
      l >> seg.sample >> seg.id >> seg.kind >> seg.x0 >> seg.y0 >> seg.x1 >> seg.y1;
      (word == "segment" ? s.segments : s.styles).push_back(seg);
    } else if (word == "hit") {
      l >> seg.sample >> seg.id >> seg.x0 >> seg.y0;
      seg.x1 = seg.x0;
      seg.y1 = seg.y0;
      s.hits.push_back(seg);
    } else if (word == "image") {
      for (double& v : s.image) l >> v;
    }
  }
  return s;
}

double distance_to_segment(double x, double y, const ScreenSegment& s) {
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0, len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((x - s.x0) * dx + (y - s.y0) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(s.x0 + t * dx - x, s.y0 + t * dy - y);
}

bool near_color(const Color& a, const Color& b, double tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

const char* kSideView = " --view side --size 960x640 ";

TEST(InspectCommand, ScreenshotIsNotBlankAndHoldsEveryRayKindsColour) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  ASSERT_TRUE(fs::exists(k.tree));
  const std::string shot = k.dir + "/kinds.png";
  // Meshes and spheres off and the legend hidden (key 8), so that only the rays carry these
  // colours.
  const auto r =
      inspect_run(sh_quote(k.tree) + kSideView +
                  "--opacity 0 --spheres none --no-image --press 8 --print-screen --screenshot " +
                  sh_quote(shot));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Screen screen = parse_screen(r.output);
  const Image image = read_image_codes(shot);
  ASSERT_EQ(image.width(), 960);
  ASSERT_EQ(image.height(), 640);

  std::set<std::string> styles;
  for (const auto& s : screen.styles) styles.insert(s.kind);
  // The known tree has all five.
  EXPECT_EQ(styles,
            (std::set<std::string>{"primary", "reflected", "refracted", "shadow", "blocked"}))
      << r.output;

  for (const std::string& style : styles) {
    const Color want = kStyleColors.at(style);
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        count += near_color(image.at(x, y), want, 0.03) ? 1 : 0;
    EXPECT_GE(count, 8) << style << ": too few pixels of its colour in " << shot;

    // And the colour is where the segment is projected: along some segment of that style.
    bool found = false;
    for (const auto& s : screen.styles) {
      if (s.kind != style || found) continue;
      for (double t : {0.5, 0.3, 0.7, 0.2, 0.8}) {
        const int cx = static_cast<int>(std::lround(s.x0 + t * (s.x1 - s.x0)));
        const int cy = static_cast<int>(std::lround(s.y0 + t * (s.y1 - s.y0)));
        for (int dy = -2; dy <= 2 && !found; ++dy)
          for (int dx = -2; dx <= 2 && !found; ++dx) {
            const int x = cx + dx, y = cy + dy;
            if (x >= 0 && y >= 0 && x < image.width() && y < image.height())
              found = near_color(image.at(x, y), want, 0.03);
          }
      }
    }
    EXPECT_TRUE(found) << style << ": its colour is not on its projected segments in " << shot;
  }
}

TEST(InspectCommand, DefaultScreenshotIsNotBlank) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  const std::string shot = k.dir + "/default.png";
  const auto r = inspect_run(sh_quote(k.tree) + " --size 800x500 --screenshot " + sh_quote(shot));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Image image = read_image_codes(shot);
  ASSERT_EQ(image.width(), 800);
  std::set<std::array<int, 3>> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) {
      const Color c = image.at(x, y);
      colours.insert({int(c.r * 255 + 0.5), int(c.g * 255 + 0.5), int(c.b * 255 + 0.5)});
    }
  EXPECT_GT(colours.size(), 200u) << "a nearly uniform screenshot: " << shot;
  int gold = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      gold += near_color(image.at(x, y), kStyleColors.at("primary"), 0.03);
  EXPECT_GT(gold, 8) << "no primary-ray colour in " << shot;
}

TEST(InspectCommand, TimingSwitchPrintsEachStageInOrderAndIsSilentWithoutIt) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  const std::string shot = k.dir + "/timed.png";
  const auto r = run_command("RAYSTEP_INSPECT_TIMING=1 " + display_prefix() + inspect() + " " +
                             sh_quote(k.tree) + " --size 400x300 --screenshot " + sh_quote(shot));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(shot));
  // "timing: read tree     0.020 s (since start  0.020 s), peak RSS 33 MB"
  const std::regex line(R"(timing: (\w[\w ]*\w) +([0-9.]+) s \(since start +([0-9.]+) s\), )"
                        R"(peak RSS ([0-9]+) MB)");
  std::vector<std::string> stages;
  double since = 0;
  long peak = 0;
  for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), line);
       it != std::sregex_iterator(); ++it) {
    stages.push_back((*it)[1]);
    // Time and the peak memory only grow from one stage to the next.
    EXPECT_GE(std::stod((*it)[3]) + 1e-3, since) << (*it)[0];
    EXPECT_GE(std::stol((*it)[4]), peak) << (*it)[0];
    since = std::stod((*it)[3]);
    peak = std::stol((*it)[4]);
  }
  const std::vector<std::string> expected = {"read tree", "load scene", "preview", "build view",
                                             "first frame"};
  EXPECT_EQ(stages, expected) << r.output;
  EXPECT_GT(peak, 0);
  const auto quiet = inspect_run(sh_quote(k.tree) + " --size 400x300 --screenshot " +
                                 sh_quote(k.dir + "/untimed.png"));
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("timing:"), std::string::npos) << quiet.output;
}

TEST(InspectCommand, ClickAtASegmentsProjectedPositionSelectsItsRay) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  // The fit view of a large window, where the rays inside the glass ball are far enough apart
  // (with the overlays hidden, the fit has the whole window).
  const std::string common =
      sh_quote(k.tree) + " --view fit --size 1400x900 --no-image --hide panel,status,legend";
  const auto listing = inspect_run(common + " --print-screen");
  ASSERT_EQ(listing.exit_code, 0) << listing.output;
  const Screen screen = parse_screen(listing.output);
  ASSERT_FALSE(screen.segments.empty()) << listing.output;

  // For each ray, a point on one of its segments that is well away from every other ray's
  // segments and hit points (the picker's tolerance is 8 pixels).
  std::vector<std::pair<int, std::array<double, 2>>> targets;
  std::map<int, std::string> kinds;
  for (const auto& s : screen.segments) {
    kinds[s.id] = s.kind;
    if (std::hypot(s.x1 - s.x0, s.y1 - s.y0) < 25) continue;
    bool taken = false;
    for (const auto& t : targets) taken = taken || t.first == s.id;
    if (taken) continue;
    for (double f : {0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8, 0.1, 0.9}) {
      const double x = s.x0 + f * (s.x1 - s.x0), y = s.y0 + f * (s.y1 - s.y0);
      if (x < 5 || y < 5 || x > 1395 || y > 895) continue;
      bool clear = true;
      for (const auto& o : screen.segments)
        clear = clear && (o.id == s.id || distance_to_segment(x, y, o) > 12);
      for (const auto& h : screen.hits)
        clear = clear && (h.id == s.id || std::hypot(h.x0 - x, h.y0 - y) > 12);
      if (clear) {
        targets.push_back({s.id, {x, y}});
        break;
      }
    }
  }
  // And a hit point clear of the other hit points: a click on it picks the ray that made it,
  // although the rays it spawned start there too.
  for (const auto& h : screen.hits) {
    bool clear = true;
    for (const auto& o : screen.hits)
      clear = clear && (o.id == h.id || std::hypot(o.x0 - h.x0, o.y0 - h.y0) > 14);
    if (clear) {
      targets.push_back({h.id, {h.x0, h.y0}});
      break;
    }
  }
  std::set<std::string> kinds_tried;
  for (const auto& t : targets) kinds_tried.insert(kinds[t.first]);
  ASSERT_GE(targets.size(), 6u) << listing.output;
  EXPECT_EQ(kinds_tried.size(), 4u) << "a ray of every kind";

  std::string clicks;
  char buf[64];
  for (const auto& t : targets) {
    std::snprintf(buf, sizeof buf, " --click-at %.1f,%.1f", t.second[0], t.second[1]);
    clicks += buf;
  }
  const auto r = inspect_run(common + clicks);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream in(r.output);
  std::string line;
  for (const auto& t : targets) {
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(
        line.rfind("picked ray " + std::to_string(t.first) + " (sample 0): " + kinds[t.first], 0),
        0u)
        << "click at " << t.second[0] << "," << t.second[1] << ": " << line;
  }
  // The last pick's fields are in the panel.
  EXPECT_NE(r.output.find("--- panel\nray " + std::to_string(targets.back().first) + ":"),
            std::string::npos)
      << r.output;

  // Far from everything: nothing.
  const auto none = inspect_run(common + " --click-at 3,450");
  EXPECT_NE(none.output.find("picked nothing"), std::string::npos) << none.output;
}

TEST(InspectCommand, PanelShowsTheRecordedFieldsAndKeysStepThroughTheTree) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  const std::string common = sh_quote(k.tree) + " --size 640x400 --no-image --print-panel";
  auto r = inspect_run(common + " --select 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* field :
       {"ray 0: primary, generation 0, children", "hit \"glass ball\"", "coefficients: part", "Kr ",
        "Kt ", "Fresnel 0.", "light 0 (feeler", "contributions: local", "reflected Kr*Ir",
        "colour (", "spheres (", "frame M:"}) {
    EXPECT_NE(r.output.find(field), std::string::npos) << field << "\n" << r.output;
  }
  // Down: first child; Right: its next sibling; Up: back to the parent.
  const auto tree = [&] {
    std::ifstream in(k.tree);
    return nlohmann::json::parse(in);
  }();
  const auto& rays = tree["pixels"][0]["samples"][0]["rays"];
  const int first = rays[0]["children"][0], second = rays[0]["children"][1];
  r = inspect_run(common + " --select 0 --press Down");
  EXPECT_NE(r.output.find("ray " + std::to_string(first) + ": "), std::string::npos) << r.output;
  r = inspect_run(common + " --select 0 --press Down --press Right");
  EXPECT_NE(r.output.find("ray " + std::to_string(second) + ": "), std::string::npos) << r.output;
  r = inspect_run(common + " --select 0 --press Down --press Right --press Up");
  EXPECT_NE(r.output.find("ray 0: primary"), std::string::npos) << r.output;
  // A shadow feeler blocked by the glass: its blocker and transmittance.
  int blocked = -1;
  for (const auto& ray : rays) {
    if (ray["kind"] == "shadow" && ray["hit"] == true && blocked < 0) blocked = ray["id"];
  }
  ASSERT_GE(blocked, 0);
  r = inspect_run(common + " --select " + std::to_string(blocked));
  EXPECT_NE(r.output.find("shadow feeler towards light"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("blocked by "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"glass ball\""), std::string::npos) << r.output;
  // Esc: the pixel's summary, the whole tree listed.
  r = inspect_run(common + " --select 0 --press Escape");
  EXPECT_NE(r.output.find("pixel 168,90 of "), std::string::npos) << r.output;
  // h: the key help.
  r = inspect_run(common + " --press h");
  EXPECT_NE(r.output.find("--- help\nraystep-inspect: keys and mouse"), std::string::npos)
      << r.output;
  r = inspect_run(common + " --press h --press h");
  EXPECT_EQ(r.output.find("--- help"), std::string::npos) << r.output;
}

TEST(InspectCommand, ClickOnTheImageTracesThatPixel) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  const std::string common = sh_quote(k.tree) + " --size 960x640";
  const auto listing = inspect_run(common + " --print-screen");
  ASSERT_EQ(listing.exit_code, 0) << listing.output;
  const Screen screen = parse_screen(listing.output);
  ASSERT_GT(screen.image[2], screen.image[0]) << listing.output;
  ASSERT_EQ(screen.image[4], 200);
  ASSERT_EQ(screen.image[5], 150);
  // Pixel 45,100 of the 200x150 image: the floor in front of the crate.
  const int px = 45, py = 100;
  const double x = screen.image[0] + (px + 0.5) / 200.0 * (screen.image[2] - screen.image[0]);
  const double y = screen.image[1] + (py + 0.5) / 150.0 * (screen.image[3] - screen.image[1]);
  char click[64];
  std::snprintf(click, sizeof click, " --click-at %.2f,%.2f", x, y);
  const auto r = inspect_run(common + click);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_NE(r.output.find("traced pixel 45,100: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pixel 45,100 of "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(traced here)"), std::string::npos) << r.output;

  // The same pixel traced by `raystep trace` has as many rays.
  const std::string other = k.dir + "/pixel-45-100.json";
  const auto t = run_command(
      sh_quote(bin_path("raystep")) + " trace " + sh_quote(source_path("scenes/showcase.json")) +
      " --stage hierarchies --width 200 --height 150 --pixel 45,100 -o " + sh_quote(other));
  ASSERT_EQ(t.exit_code, 0) << t.output;
  std::ifstream in(other);
  const auto tree = nlohmann::json::parse(in);
  const size_t rays = tree["pixels"][0]["samples"][0]["rays"].size();
  EXPECT_NE(r.output.find("traced pixel 45,100: " + std::to_string(rays) + " rays"),
            std::string::npos)
      << r.output;
}

TEST(InspectCommand, KeysFilterAndToggleLayers) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  const std::string common = sh_quote(k.tree) + kSideView + "--no-image --print-screen";
  // k: kind filter, first press shows primary rays only.
  Screen s = parse_screen(inspect_run(common + " --press k").output);
  ASSERT_FALSE(s.segments.empty());
  for (const auto& seg : s.segments) EXPECT_EQ(seg.kind, "primary");
  // g g: generation 1 only (the primary ray's children).
  const std::string json_text = [&] {
    std::ifstream in(k.tree);
    std::stringstream b;
    b << in.rdbuf();
    return b.str();
  }();
  const auto tree = nlohmann::json::parse(json_text);
  std::set<int> generation1;
  for (const auto& ray : tree["pixels"][0]["samples"][0]["rays"]) {
    if (ray["generation"] == 1) generation1.insert(ray["id"].get<int>());
  }
  s = parse_screen(inspect_run(common + " --press g --press g").output);
  std::set<int> shown;
  for (const auto& seg : s.segments) shown.insert(seg.id);
  EXPECT_EQ(shown, generation1);
  // 2: rays off, 3: hit points off.
  s = parse_screen(inspect_run(common + " --press 2 --press 3").output);
  EXPECT_TRUE(s.segments.empty());
  EXPECT_TRUE(s.hits.empty());
}

TEST(InspectCommand, ViewsAndSphereModesRender) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  for (const std::string args :
       {"--view camera", "--view top", "--view side", "--view fit --spheres all --sphere-level 2",
        "--view fit --select 2 --press s --press bracketright"}) {
    const std::string shot = k.dir + "/view.png";
    fs::remove(shot);
    const auto r = inspect_run(sh_quote(k.tree) + " --size 640x400 " + args + " --screenshot " +
                               sh_quote(shot));
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    EXPECT_TRUE(fs::exists(shot)) << args;
  }
}

struct BadCase {
  std::string name;
  std::function<void(nlohmann::json&)> edit;  // applied to the lesson tree; null: use `text`
  std::string text;
  std::vector<std::string> expected;  // substrings of the message
};

TEST(InspectCommand, BadInputExitsTwoWithAMessageNamingTheFileAndPlace) {
  REQUIRE_INSPECTOR();
  const Known& k = known();
  std::ifstream in(k.lesson_tree);
  ASSERT_TRUE(in) << k.lesson_tree;
  const nlohmann::json good = nlohmann::json::parse(in);
  const std::vector<BadCase> cases = {
      {"not-json",
       nullptr,
       "{\"format\": \"raystep-ray-tree\",\n  \"version\": [1,",
       {"not-json.json: at line 2", "expected valid JSON"}},
      {"not-a-tree", nullptr, "[1, 2, 3]", {"not-a-tree.json: at /: expected a JSON object"}},
      {"scene-file",
       nullptr,
       "{\"format\": \"raystep-scene\", \"version\": 1}",
       {"scene-file.json: at /format: expected \"raystep-ray-tree\"",
        "found string \"raystep-scene\""}},
      {"version-3",
       [](nlohmann::json& j) { j["version"] = 3; },
       "",
       {"version-3.json: at /version: expected version 1 or 2", "found number 3"}},
      {"missing-field",
       [](nlohmann::json& j) { j["pixels"][0]["samples"][0]["rays"][1].erase("direction"); },
       "",
       {"missing-field.json: at /pixels/0/samples/0/rays/1: expected a member \"direction\""}},
      {"wrong-type",
       [](nlohmann::json& j) { j["pixels"][0]["samples"][0]["rays"][0]["hit"] = "yes"; },
       "",
       {"wrong-type.json: at /pixels/0/samples/0/rays/0/hit: expected true or false, found string "
        "\"yes\""}},
      {"bad-child",
       [](nlohmann::json& j) { j["pixels"][0]["samples"][0]["rays"][0]["children"] = {9}; },
       "",
       {"bad-child.json: at /pixels/0/samples/0/rays/0/children/0: expected the id of a ray whose "
        "parent is 0"}},
      {"triangle-lacking",
       [](nlohmann::json& j) {
         j["pixels"][0]["samples"][0]["rays"][0]["surface"]["triangle"] = 5000;
         j["triangle_count"] = 9000;
       },
       "",
       {"triangle-lacking.json: at /pixels/0/samples/0/rays/0/surface/triangle: expected a "
        "triangle of",
        "found 5000"}},
      {"blocker-lacking",
       [](nlohmann::json& j) {
         j["pixels"][0]["samples"][0]["rays"][0]["lights"][0]["blockers"] = {70000};
         j["pixels"][0]["samples"][0]["rays"][0]["lights"][0]["absorption"] = {1.0};
       },
       "",
       {"blocker-lacking.json: at /pixels/0/samples/0/rays/0/lights/0/blockers/0: expected a "
        "triangle of"}},
      {"absorption-count",
       [](nlohmann::json& j) {
         j["pixels"][0]["samples"][0]["rays"][0]["lights"][0]["absorption"] = {1.0, 1.0, 1.0};
       },
       "",
       {"absorption-count.json: at /pixels/0/samples/0/rays/0/lights/0/absorption: expected one "
        "absorption factor per blocker"}},
      {"object-lacking",
       [](nlohmann::json& j) { j["pixels"][0]["samples"][0]["rays"][0]["surface"]["object"] = 40; },
       "",
       {"object-lacking.json: at /pixels/0/samples/0/rays/0/surface/object: expected an object of "
        "the header"}},
      {"other-scene",
       [](nlohmann::json& j) { j["triangle_count"] = 557; },
       "",
       {"other-scene.json: at /triangle_count: expected the 556 triangles of"}},
      {"missing-scene",
       [](nlohmann::json& j) { j["scene"] = "no/such/scene.json"; },
       "",
       {"missing-scene.json: at /scene: expected a scene file that exists",
        "\"no/such/scene.json\""}},
      {"no-pixels",
       [](nlohmann::json& j) { j["pixels"] = nlohmann::json::array(); },
       "",
       {"no-pixels.json: at /pixels: expected at least one pixel"}},
  };
  for (const BadCase& c : cases) {
    const std::string path = k.dir + "/" + c.name + ".json";
    {
      std::ofstream out(path);
      if (c.edit) {
        nlohmann::json j = good;
        c.edit(j);
        out << j.dump(1);
      } else {
        out << c.text;
      }
    }
    const auto r = run_command(inspect() + " " + sh_quote(path) + " --export-vtp " +
                               sh_quote(k.dir + "/bad-vtp"));
    EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.output;
    for (const auto& e : c.expected)
      EXPECT_NE(r.output.find(e), std::string::npos) << c.name << ": wants \"" << e << "\"\n"
                                                     << r.output;
    EXPECT_EQ(r.output.find("Segmentation"), std::string::npos) << r.output;
  }
  // The command line: a missing tree file, a pixel index beyond the tree, a scene given that is not
  // there.
  auto r = run_command(inspect() + " " + sh_quote(k.dir + "/absent.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("absent.json: expected a ray-tree file"), std::string::npos) << r.output;
  r = run_command(inspect() + " " + sh_quote(k.lesson_tree) + " --pixel-index 4 --export-vtp " +
                  sh_quote(k.dir + "/bad-vtp"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("at --pixel-index: expected a pixel of"), std::string::npos) << r.output;
  r = run_command(inspect() + " " + sh_quote(k.lesson_tree) +
                  " --scene /no/such.json --export-vtp " + sh_quote(k.dir + "/bad-vtp"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("at --scene: expected a scene file that exists"), std::string::npos)
      << r.output;
  r = run_command(inspect() + " " + sh_quote(k.lesson_tree) + " --view sideways");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(InspectCommand, ExportVtpNeedsNoDisplayAndCountsCells) {
  REQUIRE_INSPECTOR();
  const Known& k = known();
  const std::string dir = k.dir + "/vtp-lesson";
  // No display at all: the export alone must not open a window.
  const auto r = run_command("env -u DISPLAY " + inspect() + " " + sh_quote(k.lesson_tree) +
                             " --export-vtp " + sh_quote(dir));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rays.vtp: 2 cells"), std::string::npos) << r.output;  // primary + feeler
  EXPECT_NE(r.output.find("hits.vtp: 1 cells"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("meshes.vtp: 556 cells"), std::string::npos) << r.output;
  for (const char* f :
       {"rays.vtp", "hits.vtp", "spheres.vtp", "meshes.vtp", "camera.vtp", "lights.vtp"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
}

// ---- The overlays, the fit into the part they leave free, --focus, --hide, the x key --------

// What --print-screen says of the overlays: each shown overlay's rectangle, the free part of the
// window the view was fitted into, the eye and the legend's entries (window pixels, y down).
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  double area() const { return (x1 - x0) * (y1 - y0); }
};
struct Overlays {
  std::map<std::string, Rect> shown;  // panel, status, legend, image
  Rect free;
  bool has_eye = false;
  double eye_x = 0, eye_y = 0;
  std::vector<std::string> legend;
};

Overlays parse_overlays(const std::string& output) {
  Overlays o;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string word;
    l >> word;
    if (word == "overlay") {
      std::string name;
      Rect r;
      l >> name >> r.x0 >> r.y0 >> r.x1 >> r.y1;
      o.shown[name] = r;
    } else if (word == "free") {
      l >> o.free.x0 >> o.free.y0 >> o.free.x1 >> o.free.y1;
    } else if (word == "eye") {
      o.has_eye = true;
      l >> o.eye_x >> o.eye_y;
    } else if (word == "legend") {
      o.legend.push_back(line.substr(7));
    }
  }
  return o;
}

// Every drawn point: both ends of each segment, and each hit point.
std::vector<std::pair<double, double>> drawn_points(const Screen& s) {
  std::vector<std::pair<double, double>> points;
  for (const auto& seg : s.segments) {
    points.push_back({seg.x0, seg.y0});
    points.push_back({seg.x1, seg.y1});
  }
  for (const auto& h : s.hits) points.push_back({h.x0, h.y0});
  return points;
}

TEST(InspectCommand, TheFitKeepsTheDrawingAndTheEyeOutOfTheOverlays) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  // With a ray selected the panel is at its largest; the image inset is drawn (a preview).
  for (const std::string& tree : {k.tree, k.lesson_tree}) {
    const auto r = inspect_run(sh_quote(tree) + " --select 0 --size 960x600 --print-screen");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Overlays o = parse_overlays(r.output);
    for (const char* name : {"panel", "status", "legend", "image"})
      ASSERT_TRUE(o.shown.count(name)) << name << " not shown\n" << r.output;
    auto points = drawn_points(parse_screen(r.output));
    ASSERT_GE(points.size(), 4u) << r.output;
    ASSERT_TRUE(o.has_eye) << r.output;
    points.push_back({o.eye_x, o.eye_y});
    for (const auto& [x, y] : points) {
      EXPECT_TRUE(x >= 0 && x <= 960 && y >= 0 && y <= 600) << tree << ": " << x << "," << y;
      EXPECT_TRUE(o.free.contains(x, y))
          << tree << ": " << x << "," << y << " outside the free part";
      for (const auto& [name, rect] : o.shown)
        EXPECT_FALSE(rect.contains(x, y)) << tree << ": " << x << "," << y << " under the " << name;
    }
  }
}

TEST(InspectCommand, HidingOrMovingAnOverlayFreesItsArea) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  const std::string common = sh_quote(k.tree) + " --select 0 --size 960x600 --print-screen";
  const Overlays all = parse_overlays(inspect_run(common).output);
  ASSERT_TRUE(all.shown.count("panel") && all.shown.count("legend"));

  const auto r = inspect_run(common + " --hide panel,legend");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Overlays hidden = parse_overlays(r.output);
  EXPECT_FALSE(hidden.shown.count("panel")) << r.output;
  EXPECT_FALSE(hidden.shown.count("legend")) << r.output;
  EXPECT_TRUE(hidden.shown.count("image")) << r.output;
  EXPECT_GT(hidden.free.area(), all.free.area() * 1.2) << r.output;
  // The view is fitted into the larger part: the drawing spreads over where the panel was.
  bool where_the_panel_was = false;
  for (const auto& [x, y] : drawn_points(parse_screen(r.output)))
    where_the_panel_was |= all.shown.at("panel").contains(x, y);
  EXPECT_TRUE(where_the_panel_was) << r.output;

  // Key t hides the panel too; the free part grows at once (r refits into it).
  const Overlays by_key = parse_overlays(inspect_run(common + " --press t").output);
  EXPECT_FALSE(by_key.shown.count("panel"));
  EXPECT_GT(by_key.free.area(), all.free.area());

  // Key L moves the legend to the next corner clockwise (top left is the panel's, so: the
  // bottom left goes to the top left, and the panel takes the bottom left).
  const Overlays moved = parse_overlays(inspect_run(common + " --press L").output);
  ASSERT_TRUE(moved.shown.count("legend") && moved.shown.count("panel"));
  EXPECT_LT(moved.shown.at("legend").y0, 20);
  EXPECT_GT(moved.shown.at("panel").y1, 580);
}

TEST(InspectCommand, TheLegendListsOnlyTheKindsTheTreeHas) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  const std::map<std::string, std::string> label_of = {
      {"primary", "primary ray"},
      {"reflected", "reflected ray"},
      {"refracted", "refracted ray"},
      {"shadow", "shadow feeler, reaches light"},
      {"blocked", "shadow feeler, to its blocker"}};
  for (const std::string& tree : {k.tree, k.lesson_tree}) {
    const auto r = inspect_run(sh_quote(tree) + " --no-image --size 800x500 --print-screen");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::set<std::string> want;
    for (const auto& s : parse_screen(r.output).styles) want.insert(label_of.at(s.kind));
    std::set<std::string> rays_listed;
    for (const auto& e : parse_overlays(r.output).legend) {
      for (const auto& [style, label] : label_of)
        if (e == label) rays_listed.insert(e);
    }
    EXPECT_EQ(rays_listed, want) << r.output;
  }
  // Lesson 1's pixel: a primary ray and its feeler, no spheres (the BVH): nothing else listed.
  const Overlays lesson =
      parse_overlays(inspect_run(sh_quote(k.lesson_tree) + " --no-image --print-screen").output);
  for (const auto& e : lesson.legend) {
    EXPECT_EQ(e.find("reflected"), std::string::npos) << e;
    EXPECT_EQ(e.find("refracted"), std::string::npos) << e;
    EXPECT_EQ(e.find("sphere"), std::string::npos) << e;
  }
  EXPECT_NE(std::find(lesson.legend.begin(), lesson.legend.end(), "primary ray"),
            lesson.legend.end());
}

TEST(InspectCommand, FocusFramesARayAndItsSubtreeInTheFreeArea) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  // Lesson 4's pixel 196,110: ray 2 enters the slab and is totally reflected inside it (rays
  // 3 to 7 are its subtree; the stage traces no shadow feelers).
  const std::string tree = k.dir + "/lesson4.json";
  ASSERT_EQ(run_command(sh_quote(bin_path("raystep")) + " trace " +
                        sh_quote(source_path("lessons/04-refraction/scene.json")) +
                        " --pixel 196,110 --stage refraction -o " + sh_quote(tree))
                .exit_code,
            0);
  const auto json = [&] {
    std::ifstream in(tree);
    return nlohmann::json::parse(in);
  }();
  const auto& rays = json["pixels"][0]["samples"][0]["rays"];
  std::set<int> subtree{2};
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& ray : rays)
      if (ray.contains("parent") && subtree.count(ray["parent"].get<int>()) &&
          subtree.insert(ray["id"].get<int>()).second)
        grew = true;
  }
  ASSERT_GE(subtree.size(), 4u);

  // How much of the free part the subtree's segments span: the larger of width and height.
  const auto span = [&](const std::string& options, bool framed) {
    const auto r =
        inspect_run(sh_quote(tree) + " --view side --size 960x600 --print-screen " + options);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const Overlays o = parse_overlays(r.output);
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto& s : parse_screen(r.output).segments) {
      if (!subtree.count(s.id)) continue;
      if (framed) {
        EXPECT_TRUE(o.free.contains(s.x0, s.y0) && o.free.contains(s.x1, s.y1))
            << "ray " << s.id << " leaves the free part\n"
            << r.output;
      }
      x0 = std::min({x0, s.x0, s.x1});
      x1 = std::max({x1, s.x0, s.x1});
      y0 = std::min({y0, s.y0, s.y1});
      y1 = std::max({y1, s.y0, s.y1});
    }
    return std::max((x1 - x0) / (o.free.x1 - o.free.x0), (y1 - y0) / (o.free.y1 - o.free.y0));
  };
  const double whole = span("", false), focused = span("--focus 2", true);
  EXPECT_LT(whole, 0.5);     // in the whole tree's fit, the path inside the slab is small
  EXPECT_GT(focused, 0.85);  // framed, it fills the free part (less its margins)
  // --zoom 2 goes closer still: the subtree no longer fits.
  const auto zoomed = inspect_run(sh_quote(tree) +
                                  " --view side --size 960x600 --focus 2 "
                                  "--zoom 2 --print-screen");
  ASSERT_EQ(zoomed.exit_code, 0) << zoomed.output;
  const Overlays zo = parse_overlays(zoomed.output);
  bool outside = false;
  for (const auto& s : parse_screen(zoomed.output).segments)
    if (subtree.count(s.id))
      outside |= !zo.free.contains(s.x0, s.y0) || !zo.free.contains(s.x1, s.y1);
  EXPECT_TRUE(outside) << zoomed.output;
  // Key f does what --focus does, for the selected ray.
  EXPECT_GT(span("--select 2 --press f", true), 0.85);
  EXPECT_EQ(inspect_run(sh_quote(tree) + " --focus 99").exit_code, 2);
}

TEST(InspectCommand, KeyXNumbersItsScreenshotsPastTheFilesThatExist) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  const std::string dir = output_dir("InspectCommand.KeyX-shots");
  for (const char* old : {"raystep-inspect-1.png", "raystep-inspect-2.png"}) {
    std::ofstream(dir + "/" + old) << "an earlier session's screenshot";
  }
  const auto r = run_command("cd " + sh_quote(dir) + " && " + display_prefix() + inspect() + " " +
                             sh_quote(k.tree) + " --no-image --size 400x300 --press x --press x");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote raystep-inspect-3.png"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wrote raystep-inspect-4.png"), std::string::npos) << r.output;
  for (const char* old : {"raystep-inspect-1.png", "raystep-inspect-2.png"}) {
    std::ifstream in(dir + "/" + old);
    std::string text;
    std::getline(in, text);
    EXPECT_EQ(text, "an earlier session's screenshot") << old << " was overwritten";
  }
  EXPECT_EQ(read_image_codes(dir + "/raystep-inspect-3.png").width(), 400);
}

TEST(InspectCommand, ThePanelShowsNoNegativeZeroAndNoLongNumbers) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  // The showcase's camera stands at x = 0: its primary ray's origin was "(-0.000, ...".
  const std::string common = sh_quote(k.tree) + " --no-image --size 640x400 --print-panel";
  auto r = inspect_run(common + " --select 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("origin    (0.000, "), std::string::npos) << r.output;
  const std::regex negative_zero("-0(\\.0*)?(?![.0-9])"), long_number("[0-9]{8,}");
  for (const std::string& select : {"0", "2", "9", "11"}) {
    r = inspect_run(common + " --select " + select);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(std::regex_search(r.output, negative_zero)) << r.output;
    EXPECT_FALSE(std::regex_search(r.output, long_number)) << r.output;
  }
}

TEST(InspectCommand, TheKeyHelpAndTheDocsListTheSameKeys) {
  REQUIRE_DISPLAY();
  const Known& k = known();
  const auto r =
      inspect_run(sh_quote(k.tree) + " --no-image --size 640x400 --print-panel --press h");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string help = r.output.substr(r.output.find("--- help\n"));
  const auto in_help = test::keys_in_help(r.output);
  const auto in_docs = test::keys_in_docs("docs/inspector.md", "## Mouse and keys");
  EXPECT_GE(in_help.size(), 20u) << help;
  EXPECT_EQ(in_help, in_docs) << help;
}

}  // namespace
}  // namespace raystep
