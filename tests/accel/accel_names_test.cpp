// The accelerators' names (accel/accel_kind.hpp): --accel, the ray tree, and each
// accelerator's name().
#include <gtest/gtest.h>

#include "accel/factory.hpp"
#include "scene/scene.hpp"
#include "support/name_tables.hpp"

namespace raystep {
namespace {

TEST(AccelNames, AreTheCommandLines) {
  EXPECT_EQ(accel_names(), (std::vector<std::string>{"auto", "brute", "spheres", "bvh", "embree"}));
}

TEST(AccelNames, RoundTripAndRefuseOthers) {
  test::expect_table_round_trips(kAccelNames, AccelKind::embree, accel_name, parse_accel);
  test::expect_parse_refuses(parse_accel, "bvh");
  EXPECT_EQ(parse_accel("automatic"), std::nullopt);
}

// A tree records accel->name() and the inspector parses it back as an AccelKind.
TEST(AccelNames, EachAcceleratorIsCalledByItsKindsName) {
  Scene scene;
  scene.vertices.resize(3);
  scene.vertices[1].position = Vec3(1, 0, 0);
  scene.vertices[2].position = Vec3(0, 1, 0);
  scene.triangles.resize(1);
  scene.triangles[0].v = {0, 1, 2};
  scene.materials.resize(1);
  scene.objects.resize(1);
  scene.objects[0].triangle_count = 1;
  std::vector<AccelKind> kinds = {AccelKind::brute, AccelKind::spheres, AccelKind::bvh};
  if (have_embree()) kinds.push_back(AccelKind::embree);
  for (const AccelKind kind : kinds) {
    const auto accel = build_accelerator(kind, scene, TriangleTest::frame, true);
    EXPECT_EQ(accel->name(), accel_name(kind));
  }
}

}  // namespace
}  // namespace raystep
