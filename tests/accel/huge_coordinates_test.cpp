// Coordinates of any finite size. The scene loader keeps what the tracer sees within
// +-1e9 (check_world_extent), but the accelerators are built from Scene structs that tests,
// benchmarks and fuzzers make directly: each must build and answer over any finite doubles,
// including values past the float range of the BVH's boxes, without reading or writing out of
// bounds (the asan preset runs this), and the BVH must still find what brute force finds.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "accel/accel_kind.hpp"
#include "accel/brute_force.hpp"
#include "accel/factory.hpp"
#include "core/frame.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"
#include "support/run.hpp"

namespace raystep {
namespace {

// Random triangles whose corners span `magnitude` around the origin, with a few at the
// extremes of the range.
Scene scattered_triangles(double magnitude, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene s;
  s.materials.push_back({});
  s.objects.push_back({});
  for (int i = 0; i < n; ++i) {
    const double scale = i % 7 == 0 ? magnitude : magnitude * 1e-3;
    const Vec3 c(u(rng) * magnitude, u(rng) * magnitude, u(rng) * magnitude);
    const auto base = static_cast<uint32_t>(s.vertices.size());
    for (int k = 0; k < 3; ++k) {
      Vertex v;
      v.position = c + scale * Vec3(u(rng), u(rng), u(rng));
      s.vertices.push_back(v);
    }
    Triangle t;
    t.v = {base, base + 1, base + 2};
    s.triangles.push_back(t);
  }
  s.objects[0].triangle_count = static_cast<uint32_t>(s.triangles.size());
  return s;
}

RayQuery query_towards(const Vec3& target, double distance) {
  RayQuery q;
  const Vec3 origin = target + Vec3(0.3, 0.2, 1.0) * distance;
  q.frame = Frame::from_ray(origin, target - origin);
  q.ray = Ray{q.frame.world_origin(), glm::normalize(q.frame.world_direction())};
  return q;
}

TEST(huge_coordinates, every_accelerator_builds_and_answers_for_any_finite_size) {
  std::vector<AccelKind> kinds = {AccelKind::brute, AccelKind::spheres, AccelKind::bvh};
  if (have_embree()) kinds.push_back(AccelKind::embree);
  // From ordinary sizes to past the float range (3.4e38) and near the double one.
  for (const double magnitude : {1.0, 1e9, 1e20, 1e37, 1e39, 1e100, 1e300}) {
    SCOPED_TRACE("coordinates up to " + std::to_string(magnitude));
    // 5000 triangles: enough that the BVH bins its nodes rather than sweeping them.
    const Scene s = scattered_triangles(magnitude, 5000, 11);
    for (const AccelKind kind : kinds) {
      const auto accel = build_accelerator(kind, s, TriangleTest::frame, false);
      for (int i = 0; i < 50; ++i) {
        TraversalCounts c;
        const auto q = query_towards(s.vertex(uint32_t(i * 97 % s.triangles.size()), 0), magnitude);
        const auto hit = accel->nearest(q, c);
        if (hit) EXPECT_LT(hit->triangle, s.triangles.size());
        size_t hits = 0;
        accel->all_hits(
            q, [&](const Hit&) { return ++hits < 1000; }, c);
      }
    }
  }
}

// Where the numbers still mean something (within the float range), the BVH is exact: it finds
// the same triangle at the same distance as brute force.
TEST(huge_coordinates, the_bvh_agrees_with_brute_force_up_to_the_float_range) {
  for (const double magnitude : {1e9, 1e20, 1e30}) {
    SCOPED_TRACE("coordinates up to " + std::to_string(magnitude));
    const Scene s = scattered_triangles(magnitude, 5000, 12);
    const BruteForce brute_force(s, TriangleTest::frame);
    const Accelerator& brute = brute_force;
    const auto bvh = build_accelerator(AccelKind::bvh, s, TriangleTest::frame, false);
    int hits = 0;
    for (int i = 0; i < 200; ++i) {
      TraversalCounts c;
      const auto q =
          query_towards(s.vertex(uint32_t(i * 31 % s.triangles.size()), 1) * 0.999, magnitude);
      const auto want = brute.nearest(q, c), got = bvh->nearest(q, c);
      ASSERT_EQ(got.has_value(), want.has_value()) << "ray " << i;
      if (!got) continue;
      ++hits;
      EXPECT_EQ(got->triangle, want->triangle) << "ray " << i;
      EXPECT_EQ(got->t, want->t) << "ray " << i;
    }
    EXPECT_GT(hits, 20);
  }
}

// The loader's side: a sphere of the largest radius scaled by the largest factor five times,
// each value within its limit, is refused at its transform, before any accelerator sees it.
TEST(huge_coordinates, the_loader_refuses_positions_past_the_limit_after_the_transform) {
  const std::string dir = test::output_dir("huge_coordinates");
  std::ofstream(dir + "/scene.json") << R"({
    "format": "raystep-scene", "version": 1,
    "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0], "width": 16, "height": 12 },
    "lights": [ { "type": "omni", "position": [1e9, 0, 0] } ],
    "materials": [ { "name": "m" } ],
    "objects": [ { "material": "m", "shape": { "type": "sphere", "radius": 1, "subdivisions": 1 } },
                 { "material": "m", "shape": { "type": "sphere", "radius": 1e9, "subdivisions": 1 },
                   "transform": [ { "scale": 1e6 }, { "scale": 1e6 }, { "scale": 1e6 }, { "scale": 1e6 },
                                  { "scale": 1e6 } ] } ],
    "scene_move": { "transform": [ { "translate": [1, 0, 0] } ], "move_lights": true } })";
  for (const std::string command :
       {"render " + dir + "/scene.json -o " + dir + "/out.png",
        "trace " + dir + "/scene.json --pixel 1,1 -o " + dir + "/out.json"}) {
    const auto r = test::run_command(test::bin_path("raystep") + " " + command);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("at /lights/0: expected positions within +-1e9 world units"),
              std::string::npos)
        << r.output;
  }
  // Without the light past the limit, the sphere is next.
  std::ifstream in(dir + "/scene.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("[1e9, 0, 0]"), 11, "[1, 1, 1]");
  std::ofstream(dir + "/scene.json") << text;
  const auto r = test::run_command(test::bin_path("raystep") + " trace " + dir +
                                   "/scene.json --pixel 1,1 -o " + dir + "/out.json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("at /objects/1/transform: expected positions within +-1e9"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("found vertex 0 at (-5.257e+38, 8.507e+38, 0)"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.json"));
}

}  // namespace
}  // namespace raystep
