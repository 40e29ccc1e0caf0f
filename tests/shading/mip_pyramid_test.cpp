// The MIP pyramid of lesson 5 (shading/mip_pyramid.hpp), with answers known in advance: a
// constant texture is that constant at every level and every lookup; each level is the box
// mean of the one before, so the coarsest is the mean of the texture; the bilinear lookup wraps
// around, so the texture repeats without a seam; the level follows log2 of the footprint in
// texels.
#include "shading/mip_pyramid.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace raystep {
namespace {

void expect_near(const Color& got, const Color& want, double tolerance, const std::string& what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], tolerance) << what << " channel " << c;
}

TEST(mip_pyramid, a_constant_texture_is_the_constant_at_every_level) {
  const Color grey(0.3, 0.5, 0.7);
  const Image texture(12, 5, grey);  // sides that are no powers of two, one of them odd
  const MipPyramid pyramid(texture);
  // 12 x 5, 6 x 2, 3 x 1, 1 x 1.
  ASSERT_EQ(pyramid.levels(), 4);
  EXPECT_EQ(pyramid.level(1).width(), 6);
  EXPECT_EQ(pyramid.level(1).height(), 2);
  EXPECT_EQ(pyramid.level(3).width(), 1);
  EXPECT_EQ(pyramid.level(3).height(), 1);
  for (int k = 0; k < pyramid.levels(); ++k)
    for (int y = 0; y < pyramid.level(k).height(); ++y)
      for (int x = 0; x < pyramid.level(k).width(); ++x)
        expect_near(pyramid.level(k).at(x, y), grey, 1e-6, "level " + std::to_string(k));
  for (const double footprint : {0.0, 0.01, 0.1, 0.3, 1.0, 10.0})
    expect_near(pyramid.sample(0.37, -2.2, footprint), grey, 1e-6, std::to_string(footprint));
}

TEST(mip_pyramid, the_coarsest_level_of_a_checker_is_its_mean) {
  Image checker(2, 2, Color(1.0));
  checker.set(1, 0, Color(0.0));
  checker.set(0, 1, Color(0.0, 0.5, 0.0));
  const MipPyramid pyramid(checker);
  ASSERT_EQ(pyramid.levels(), 2);
  expect_near(pyramid.level(1).at(0, 0), Color(0.5, 0.625, 0.5), 1e-7, "level 1");
  // A footprint of the whole texture reads that level alone, wherever it is asked.
  expect_near(pyramid.sample(0.1, 0.8, 1.0), Color(0.5, 0.625, 0.5), 1e-7, "lookup");
  // Of 3 texels (an odd side), the middle one is shared: the mean stays the mean.
  Image row(3, 1);
  row.set(0, 0, Color(0.0));
  row.set(1, 0, Color(0.3));
  row.set(2, 0, Color(0.9));
  expect_near(half_size(row).at(0, 0), Color(0.4), 1e-7, "odd side");
}

TEST(mip_pyramid, the_lookup_is_continuous_across_the_wrap) {
  Image ramp(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) ramp.set(x, y, Color(x / 7.0, y / 7.0, 0.25));
  // At a texel's centre: that texel.
  expect_near(bilinear_wrapped(ramp, 2.5 / 8, 5.5 / 8), ramp.at(2, 5), 1e-12, "centre");
  // At the left edge (s = 0), half of the first column and half of the last, which is what
  // s = 1 gives too, and s a hair inside either side.
  const Color edge = (ramp.at(0, 3) + ramp.at(7, 3)) * 0.5;
  for (const double s : {0.0, 1.0, 1e-12, 1.0 - 1e-12, -3.0, 5.0})
    expect_near(bilinear_wrapped(ramp, s, 3.5 / 8), edge, 1e-9, "s = " + std::to_string(s));
  const Color top = (ramp.at(4, 0) + ramp.at(4, 7)) * 0.5;
  expect_near(bilinear_wrapped(ramp, 4.5 / 8, 0.0), top, 1e-12, "t = 0");
  expect_near(bilinear_wrapped(ramp, 4.5 / 8, 1.0), top, 1e-12, "t = 1");
}

TEST(mip_pyramid, the_level_follows_the_footprint_in_texels) {
  // 256 x 128: 9 levels (256, 128, ..., 1 texel wide). A footprint of 2^k texels is level k.
  EXPECT_DOUBLE_EQ(mip_level(1.0 / 256, 256, 128, 9), 0.0);
  EXPECT_DOUBLE_EQ(mip_level(4.0 / 256, 256, 128, 9), 2.0);
  EXPECT_NEAR(mip_level(std::sqrt(2.0) * 8 / 256, 256, 128, 9), 3.5, 1e-12);
  EXPECT_DOUBLE_EQ(mip_level(-4.0 / 256, 256, 128, 9), 2.0);  // a width, whatever its sign
  // Smaller than a texel (magnified): level 0. The whole texture or more: the last level.
  EXPECT_DOUBLE_EQ(mip_level(1e-6, 256, 128, 9), 0.0);
  EXPECT_DOUBLE_EQ(mip_level(0.0, 256, 128, 9), 0.0);
  EXPECT_DOUBLE_EQ(mip_level(1.0, 256, 128, 9), 8.0);
  EXPECT_DOUBLE_EQ(mip_level(50.0, 256, 128, 9), 8.0);
  EXPECT_DOUBLE_EQ(mip_level(NAN, 256, 128, 9), 0.0);
  // Between two levels the lookup blends them: half way, half of each.
  Image stripes(4, 4, Color(1.0));
  for (int y = 0; y < 4; ++y) stripes.set(0, y, Color(0.0));
  const MipPyramid pyramid(stripes);
  const double s = 0.5 / 4, t = 0.5;  // the centre of column 0
  const Color level0 = bilinear_wrapped(pyramid.level(0), s, t);
  const Color level1 = bilinear_wrapped(pyramid.level(1), s, t);
  expect_near(pyramid.sample(s, t, std::sqrt(2.0) / 4), (level0 + level1) * 0.5, 1e-12, "half way");
  expect_near(pyramid.sample(s, t, 1.0 / 4), level0, 1e-12, "level 0");
  expect_near(pyramid.sample(s, t, 2.0 / 4), level1, 1e-12, "level 1");
}

}  // namespace
}  // namespace raystep
