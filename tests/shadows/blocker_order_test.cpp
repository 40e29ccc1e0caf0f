// A feeler's blockers are listed nearest first in every case (docs/ray-tree-format.md), also
// when an opaque surface stops the search: then which crossings were found first depends on
// the accelerator's order, here brute force's (triangle index), which is not the distance's.
#include <gtest/gtest.h>

#include "accel/brute_force.hpp"
#include "core/frame.hpp"
#include "optics/transparency.hpp"
#include "scene/scene.hpp"
#include "shadows/feeler.hpp"

namespace raystep {
namespace {

// Three sheets across the z axis, each its own object: index 0 at z = 3 (glass), 1 at z = 1
// (glass), 2 at z = 2 (opaque).
Scene three_sheets() {
  Scene s;
  Material glass;
  glass.kt = 0.6;
  Material wall;
  s.materials = {glass, wall};
  const double zs[3] = {3.0, 1.0, 2.0};
  const uint32_t material[3] = {0, 0, 1};
  for (uint32_t i = 0; i < 3; ++i) {
    for (const Vec3 corner : {Vec3(-5, -5, zs[i]), Vec3(5, -5, zs[i]), Vec3(0, 5, zs[i])}) {
      Vertex v;
      v.position = corner;
      s.vertices.push_back(v);
    }
    Triangle t;
    t.v = {3 * i, 3 * i + 1, 3 * i + 2};
    t.material = material[i];
    t.object = i;
    s.triangles.push_back(t);
    Object o;
    o.first_triangle = i;
    o.triangle_count = 1;
    s.objects.push_back(o);
  }
  return s;
}

// A feeler from (0.1, 0.2, 0) along +z, through all three sheets, as far as z = 10.
RayQuery feeler_through_the_sheets() {
  RayQuery q;
  q.frame = Frame::from_ray(Vec3(0.1, 0.2, 0.0), Vec3(0, 0, 1));
  q.ray = Ray{q.frame.world_origin(), glm::normalize(q.frame.world_direction())};
  q.t_max = 10.0;
  return q;
}

TEST(blocker_order, an_opaque_stop_lists_its_blockers_nearest_first) {
  const Scene s = three_sheets();
  const BruteForce brute(s, TriangleTest::frame);
  RayQuery q = feeler_through_the_sheets();
  TraversalCounts counts;
  const FeelerResult r =
      cast_feeler(s, brute, TransparencyModel::simple, TriangleTest::frame, q, counts, nullptr);
  EXPECT_EQ(r.transmittance, 0.0);
  // Found in the order 0, 1, 2 (z = 3, 1, 2); listed by distance.
  EXPECT_EQ(r.blockers, (std::vector<uint32_t>{1, 2, 0}));
  // Without the wall the two panes pass kt each, nearest first too.
  q.t_max = 1.5;
  const FeelerResult near =
      cast_feeler(s, brute, TransparencyModel::simple, TriangleTest::frame, q, counts, nullptr);
  EXPECT_EQ(near.blockers, (std::vector<uint32_t>{1}));
  EXPECT_DOUBLE_EQ(near.transmittance, 0.6);
}

// A render without a ray tree asks for no list (list_blockers = false): an opaque stop then
// gives the same transmittance with no blockers, and a feeler that passes still lists its own.
TEST(blocker_order, unlisted_blockers_change_no_transmittance) {
  const Scene s = three_sheets();
  const BruteForce brute(s, TriangleTest::frame);
  RayQuery q = feeler_through_the_sheets();
  TraversalCounts counts;
  const FeelerResult stopped = cast_feeler(s, brute, TransparencyModel::simple, TriangleTest::frame,
                                           q, counts, nullptr, false);
  EXPECT_EQ(stopped.transmittance, 0.0);
  EXPECT_TRUE(stopped.blockers.empty());
  EXPECT_TRUE(stopped.absorption.empty());
  q.t_max = 3.5;  // both panes and the wall: stopped again, by the wall between them
  EXPECT_EQ(cast_feeler(s, brute, TransparencyModel::simple, TriangleTest::frame, q, counts,
                        nullptr, false)
                .transmittance,
            0.0);
  q.t_max = 1.5;  // the nearest pane only: 0.6 passes, listed or not
  const FeelerResult passed = cast_feeler(s, brute, TransparencyModel::simple, TriangleTest::frame,
                                          q, counts, nullptr, false);
  EXPECT_DOUBLE_EQ(passed.transmittance, 0.6);
  EXPECT_EQ(passed.blockers, (std::vector<uint32_t>{1}));
}

}  // namespace
}  // namespace raystep
