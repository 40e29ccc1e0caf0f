// The inspector's model of a tree: the reader's checks and what is drawn for each ray.
#include "drawing.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "scene_link.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"
#include "trace/tree_reader.hpp"

namespace raystep::inspect {
namespace {

std::string sh_quote(const std::string& s) { return "'" + s + "'"; }

// The glass-ball pixel of the showcase at 200x150, traced once per process.
const std::string& glass_tree() {
  static const std::string path = [] {
    // A folder per test: ctest runs each test in its own process, in parallel.
    const std::string dir =
        test::output_dir(std::string("InspectDrawing.") +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const std::string p = dir + "/glass.json";
    test::run_command(sh_quote(test::bin_path("raystep")) + " trace " +
                      sh_quote(test::source_path("scenes/showcase.json")) +
                      " --stage hierarchies --width 200 --height 150 --pixel 168,90 -o " +
                      sh_quote(p));
    return p;
  }();
  return path;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

TEST(InspectReader, ReadsTheTreeAndChecksItsReferences) {
  const TreeFile t = read_tree_file(glass_tree());
  ASSERT_EQ(t.pixels.size(), 1u);
  EXPECT_EQ(t.pixels[0].x, 168);
  EXPECT_EQ(t.pixels[0].y, 90);
  EXPECT_EQ(t.camera.width, 200);
  EXPECT_EQ(t.options.stage, Stage::hierarchies);
  EXPECT_EQ(t.accel, "spheres");
  EXPECT_FALSE(t.spheres.empty());
  const Sample& s = t.pixels[0].samples[0];
  EXPECT_EQ(s.rays[0].start.kind, RayKind::primary);
  EXPECT_TRUE(s.rays[0].surface.has_value());

  // A sphere id beyond the header's list names the place.
  nlohmann::json j = nlohmann::json::parse(read_text(glass_tree()));
  j["pixels"][0]["samples"][0]["rays"][0]["traversal"]["spheres_tested"][0][0] = 99999999;
  try {
    parse_tree(j.dump(), "edited.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "edited.json");
    EXPECT_EQ(e.place(), "/pixels/0/samples/0/rays/0/traversal/spheres_tested/0/0");
  }
}

TEST(InspectDrawing, EachRayIsASegmentEndingWhereItStopped) {
  const TreeFile t = read_tree_file(glass_tree());
  std::vector<std::string> warnings;
  const Scene scene = load_scene_for(t, find_scene(t, ""), &warnings);
  EXPECT_TRUE(warnings.empty());
  const PixelTree& p = t.pixels[0];
  const Lengths lengths = lengths_for(p, scene);
  const Drawing d = draw_pixel(p, scene, Filter{}, lengths);
  const Sample& s = p.samples[0];
  int blocked = 0;
  for (const RayNode& n : s.rays) {
    std::vector<const Segment*> mine;
    for (const Segment& seg : d.segments) {
      if (seg.node.id == n.id) mine.push_back(&seg);
    }
    ASSERT_FALSE(mine.empty()) << "ray " << n.id;
    EXPECT_LT(glm::length(mine[0]->a - n.start.ray.origin), 1e-12);
    if (n.start.kind == RayKind::shadow) {
      const Vec3 light_end =
          n.start.ray.origin + n.start.t_max * glm::normalize(n.start.ray.direction);
      if (n.result.hit) {
        // Red up to the blocker, which lies on the feeler before the light.
        ++blocked;
        EXPECT_EQ(mine[0]->style, Style::blocked);
        EXPECT_LT(glm::length(mine[0]->b - n.start.ray.origin), n.start.t_max);
        EXPECT_LT(glm::length(mine.back()->b - light_end), 1e-9);
      } else {
        EXPECT_EQ(mine[0]->style, Style::shadow);
        EXPECT_LT(glm::length(mine[0]->b - light_end), 1e-9);
      }
    } else if (n.surface) {
      EXPECT_LT(glm::length(mine[0]->b - n.surface->point), 1e-12);
      EXPECT_FALSE(mine[0]->open);
    } else if (n.result.depth_limit || n.result.weight_cut) {
      EXPECT_TRUE(mine[0]->stub);
    } else {
      EXPECT_TRUE(mine[0]->open);
      EXPECT_NEAR(glm::length(mine[0]->b - mine[0]->a), lengths.miss, 1e-9);
    }
  }
  EXPECT_GT(blocked, 0);
  EXPECT_EQ(d.hits.size(),
            static_cast<size_t>(std::count_if(s.rays.begin(), s.rays.end(), [](const RayNode& n) {
              return n.surface.has_value();
            })));

  // The filter: generation 1 only.
  Filter g1;
  g1.generation = 1;
  for (const Segment& seg : draw_pixel(p, scene, g1, lengths).segments)
    EXPECT_EQ(s.rays[seg.node.id].start.generation, 1);
}

TEST(InspectDrawing, ATracedPixelMatchesTheRecordedOne) {
  TreeFile t = read_tree_file(glass_tree());
  Scene scene = load_scene_for(t, find_scene(t, ""), nullptr);
  PixelTracer tracer(scene, t);
  const PixelTree again = tracer.trace(168, 90);
  const PixelTree& recorded = t.pixels[0];
  ASSERT_EQ(again.samples.size(), recorded.samples.size());
  const auto& a = again.samples[0].rays;
  const auto& b = recorded.samples[0].rays;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start.kind, b[i].start.kind);
    EXPECT_EQ(a[i].children, b[i].children);
    EXPECT_EQ(a[i].spheres_tested, b[i].spheres_tested);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[i].result.color[k], b[i].result.color[k], 1e-12);
  }
  EXPECT_NEAR(again.value.r, recorded.value.r, 1e-6);
}

}  // namespace
}  // namespace raystep::inspect
