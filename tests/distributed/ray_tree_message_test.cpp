// A traced pixel between ranks (distributed/ray_tree_message.hpp): every record of its trees
// comes back with the values it left with, the optional and repeated ones included.
#include "ray_tree_message.hpp"

#include <gtest/gtest.h>

namespace raystep::distributed {
namespace {

PixelTrees sample_pixel() {
  RayNode primary;
  primary.id = 0;
  primary.start.kind = RayKind::primary;
  primary.start.pixel = Vec2(3.25, 4.75);
  primary.start.weight = 1.0;
  SurfaceRecord s;
  s.t = 2.5;
  s.triangle = 17;
  s.material = 2;
  s.texel = std::make_pair(5, 9);
  s.color = Color(0.1, 0.2, 0.3);
  s.crossed = {{17, 1, true}, {30, 2, false}};
  primary.surface = s;
  SecondaryRecord sec;
  sec.fresnel = 0.04;
  sec.kt = 0.96;
  primary.secondary = sec;
  LightRecord l;
  l.light = 1;
  l.feeler = 1;
  l.blockers = {30, 31};
  l.absorption = {0.5, 0.25};
  l.specular = Color(0.7, 0.0, 0.0);
  primary.lights = {l};
  primary.spheres_tested = {{0, true}, {4, false}};
  primary.triangles_tested = 12;
  primary.result.color = Color(0.4, 0.5, 0.6);
  primary.result.hit = true;
  primary.children = {1};
  RayNode feeler;
  feeler.id = 1;
  feeler.start.kind = RayKind::shadow;
  feeler.start.parent = 0;
  feeler.result.weight_cut = true;
  RayTree tree;
  tree.point = Vec2(3.25, 4.75);
  tree.rays = {primary, feeler};
  return {3, 4, Color(0.4, 0.5, 0.6), {tree, tree}};
}

TEST(RayTreeMessage, EveryRecordComesBack) {
  const PixelTrees p = unpack_pixel_trees(pack_pixel_trees(sample_pixel()));
  EXPECT_EQ(p.x, 3);
  EXPECT_EQ(p.y, 4);
  EXPECT_EQ(p.value.g, 0.5);
  ASSERT_EQ(p.samples.size(), 2u);
  const RayTree& t = p.samples[1];
  EXPECT_EQ(t.point.y, 4.75);
  ASSERT_EQ(t.rays.size(), 2u);
  const RayNode& n = t.rays[0];
  ASSERT_TRUE(n.surface.has_value());
  EXPECT_EQ(n.surface->t, 2.5);
  EXPECT_EQ(n.surface->material, 2u);
  ASSERT_TRUE(n.surface->texel.has_value());
  EXPECT_EQ(n.surface->texel->second, 9);
  ASSERT_EQ(n.surface->crossed.size(), 2u);
  EXPECT_FALSE(n.surface->crossed[1].front_face);
  ASSERT_TRUE(n.secondary.has_value());
  EXPECT_EQ(n.secondary->fresnel.value_or(-1), 0.04);
  ASSERT_EQ(n.lights.size(), 1u);
  EXPECT_EQ(n.lights[0].blockers[1], 31u);
  EXPECT_EQ(n.lights[0].absorption[1], 0.25);
  EXPECT_EQ(n.lights[0].specular.r, 0.7);
  ASSERT_EQ(n.spheres_tested.size(), 2u);
  EXPECT_EQ(n.spheres_tested[1].first, 4u);
  EXPECT_FALSE(n.spheres_tested[1].second);
  EXPECT_EQ(n.triangles_tested, 12u);
  EXPECT_TRUE(n.result.hit);
  EXPECT_EQ(n.children, std::vector<int>{1});
  const RayNode& f = t.rays[1];
  EXPECT_EQ(f.start.kind, RayKind::shadow);
  EXPECT_EQ(f.start.parent, 0);
  EXPECT_FALSE(f.surface.has_value());
  EXPECT_FALSE(f.secondary.has_value());
  EXPECT_TRUE(f.result.weight_cut);
}

TEST(RayTreeMessage, BytesLeftOverAreAnError) {
  auto bytes = pack_pixel_trees(sample_pixel());
  bytes.push_back(0);
  EXPECT_THROW(unpack_pixel_trees(bytes), std::runtime_error);
}

}  // namespace
}  // namespace raystep::distributed
