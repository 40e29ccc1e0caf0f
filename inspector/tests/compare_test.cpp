// --compare's model: where two trees of one pixel part (tree_compare.hpp), and the dashes the
// second tree is drawn with (compare_layer.hpp). Trees made by hand, so each case is one change.
#include <gtest/gtest.h>
#include <vtkCellArray.h>

#include "compare_layer.hpp"
#include "core/error.hpp"
#include "tree_compare.hpp"

namespace raystep::inspect {
namespace {

RayNode ray(int id, RayKind kind, int parent, const Vec3& direction) {
  RayNode n;
  n.id = id;
  n.start.kind = kind;
  n.start.parent = parent;
  n.start.generation = parent < 0 ? 0 : 1;
  n.start.ray = Ray{Vec3(0, 1, 3), direction};
  n.result.color = Color(0.5, 0.25, 0.125);
  return n;
}

// A primary ray with a reflected and a refracted child.
PixelTree three_rays() {
  PixelTree p;
  p.x = 12;
  p.y = 34;
  Sample s;
  s.rays = {ray(0, RayKind::primary, -1, {0, 0, -1}), ray(1, RayKind::reflected, 0, {0, 1, 0}),
            ray(2, RayKind::refracted, 0, {0, -0.6, -0.8})};
  s.rays[0].children = {1, 2};
  p.samples.push_back(s);
  return p;
}

TEST(InspectCompare, TheSameTreeAgrees) {
  const TreeDifference d = compare_pixels(three_rays(), three_rays());
  EXPECT_TRUE(d.same());
  EXPECT_NE(describe_difference(d, "yours").find("agree"), std::string::npos);
}

TEST(InspectCompare, RoundingInTheLastDigitsIsNoDifference) {
  PixelTree b = three_rays();
  b.samples[0].rays[2].start.ray.direction.y += 1e-12;
  EXPECT_TRUE(compare_pixels(three_rays(), b).same());
}

TEST(InspectCompare, FindsTheFirstDifferingRayAndField) {
  PixelTree b = three_rays();
  b.samples[0].rays[2].start.ray.direction = {0, -0.5, -0.866025};
  b.samples[0].rays[2].result.color = Color(1.0);  // later in the same ray: not the first field
  const TreeDifference d = compare_pixels(three_rays(), b);
  ASSERT_TRUE(d.first.has_value());
  EXPECT_EQ(d.first->ray, (NodeRef{0, 2}));
  EXPECT_EQ(d.first->field, "direction");
  EXPECT_EQ(d.first->first, "(0, -0.6, -0.8)");
  EXPECT_EQ(d.first->second, "(0, -0.5, -0.866025)");
  const std::string text = describe_difference(d, "yours");
  EXPECT_NE(text.find("first differing ray 2 (sample 0): direction"), std::string::npos) << text;
  EXPECT_NE(text.find("yours        (0, -0.5, -0.866025)"), std::string::npos) << text;
  EXPECT_NE(text.find("the engine's (0, -0.6, -0.8)"), std::string::npos) << text;
}

TEST(InspectCompare, ASecondaryCoefficientDiffers) {
  PixelTree a = three_rays(), b = three_rays();
  a.samples[0].rays[0].secondary = SecondaryRecord{0.9, 0.1, 0.8, 0.04, false, false};
  b.samples[0].rays[0].secondary = SecondaryRecord{0.9, 0.1, 0.85, 0.04, false, false};
  const TreeDifference d = compare_pixels(a, b);
  ASSERT_TRUE(d.first.has_value());
  EXPECT_EQ(d.first->ray, (NodeRef{0, 0}));
  EXPECT_EQ(d.first->field, "secondary kt");
}

TEST(InspectCompare, ARayOnlyOneTreeHasIsANoteNotAHighlight) {
  PixelTree b = three_rays();
  b.samples[0].rays.push_back(ray(3, RayKind::shadow, 0, {0, 1, 0}));
  b.samples[0].rays[0].children = {1, 2};
  const TreeDifference d = compare_pixels(three_rays(), b);
  EXPECT_FALSE(d.first.has_value());
  EXPECT_EQ(d.note, "rays: 4 against 3");
  EXPECT_FALSE(d.same());
}

TEST(InspectCompare, OnlyTheTraversalDiffersWhenAnotherAcceleratorFoundTheSameRays) {
  PixelTree a = three_rays(), b = three_rays();
  a.samples[0].rays[1].triangles_tested = 2;
  b.samples[0].rays[1].triangles_tested = 80112;
  const TreeDifference d = compare_pixels(a, b);
  EXPECT_TRUE(d.same()) << "the physics agree";
  ASSERT_TRUE(d.traversal.has_value());
  EXPECT_EQ(d.traversal->ray, (NodeRef{0, 1}));
  EXPECT_EQ(d.traversal->field, "triangles tested");
  const std::string text = describe_difference(d, "brute", "bvh");
  EXPECT_NE(text.find("the trees agree, ray by ray"), std::string::npos) << text;
  EXPECT_NE(text.find("found by other work: ray 1 (sample 0), triangles tested"), std::string::npos)
      << text;
  EXPECT_NE(text.find("brute 80112"), std::string::npos) << text;
  EXPECT_NE(text.find("bvh   2"), std::string::npos) << text;

  // A physics difference wins: the traversal is not reported beside it.
  b.samples[0].rays[2].result.color = Color(1.0);
  const TreeDifference e = compare_pixels(a, b);
  ASSERT_TRUE(e.first.has_value());
  EXPECT_EQ(e.first->field, "colour");
  EXPECT_FALSE(e.traversal.has_value());
}

TEST(InspectCompare, NamesTheOptionsTheTwoTreesWereTracedWith) {
  TreeFile a, b;
  a.accel = b.accel = "bvh";
  EXPECT_TRUE(option_differences(a, b).empty());
  b.options.transparency = TransparencyModel::simple;
  b.options.depth = 3;
  b.accel = "brute";
  const std::vector<std::string> expected = {"depth: 3 against 5",
                                             "transparency: simple against refraction",
                                             "accelerator: brute against bvh"};
  EXPECT_EQ(option_differences(a, b), expected);
}

TreeFile file_with(const PixelTree& p, const std::string& path) {
  TreeFile t;
  t.path = path;
  t.camera.width = 64;
  t.camera.height = 48;
  t.pixels.push_back(p);
  return t;
}

TEST(InspectCompare, TheSecondTreeMustHoldTheShownPixelAtTheSameImageSize) {
  const TreeFile first = file_with(three_rays(), "engine.json");
  const Comparison c =
      match_comparison(first, first.pixels[0], file_with(three_rays(), "yours.json"), "yours");
  EXPECT_EQ(c.x, 12);
  EXPECT_TRUE(c.difference.same());

  PixelTree elsewhere = three_rays();
  elsewhere.x = 13;
  try {
    match_comparison(first, first.pixels[0], file_with(elsewhere, "yours.json"), "yours");
    FAIL() << "no error for a tree of another pixel";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "yours.json");
    EXPECT_EQ(e.place(), "/pixels");
    EXPECT_NE(std::string(e.what()).find("pixel 12,34"), std::string::npos) << e.what();
  }
  TreeFile bigger = file_with(three_rays(), "yours.json");
  bigger.camera.width = 640;
  EXPECT_THROW(match_comparison(first, first.pixels[0], bigger, "yours"), InputError);
}

TEST(InspectCompare, DashesCutEverySegmentIntoAtLeastThree) {
  Segment long_one, short_one;
  long_one.a = Vec3(0.0);
  long_one.b = Vec3(10, 0, 0);
  short_one.a = Vec3(0.0);
  short_one.b = Vec3(0, 0.01, 0);
  auto dashes = dashed_lines({long_one}, 1.0, 0.6);
  EXPECT_EQ(dashes->GetNumberOfLines(), 10);
  dashes = dashed_lines({short_one}, 1.0, 0.6);
  EXPECT_EQ(dashes->GetNumberOfLines(), 3);
}

}  // namespace
}  // namespace raystep::inspect
