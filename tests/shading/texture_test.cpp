// SPEC 6, textures, with scenes/textures/checker.png (512 x 512, squares of 32 texels in two
// colours) on the plane of analytic_scene.hpp (u along +X, v along -Z, 0..1 over the plane).
//   nearest: the texel whose centre is nearest: only the two checker colours ever appear, and
//            each pixel shows the texel under its own hit point;
//   mipmap:  averaged over the pixel's footprint: far away, where a pixel covers several
//            squares, the average of the two colours, and far less variation than nearest.
// The ground has Ka = 1, Kd = Ks = 0 under ambient light 1, so a pixel is exactly C, the texel.
#include "shading/texture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <set>
#include <tuple>

#include "shading/analytic_scene.hpp"
#include "support/paths.hpp"

namespace raystep {
namespace {

using Key = std::tuple<float, float, float>;
Key key(const Color& c) { return {float(c.r), float(c.g), float(c.b)}; }

test::PlaneScene textured_plane(double camera_height, double size) {
  test::PlaneScene ps;
  ps.camera_height = camera_height;
  ps.plane_size = size;
  ps.ground.ka = 1.0;
  ps.ground.kd = 0.0;
  ps.ambient = Color(1.0);
  ps.background = {0.0, 0.0, 1.0};
  ps.ground_extra = ", \"texture\": \"" + test::source_path("scenes/textures/checker.png") + "\"";
  return ps;
}

// The two colours of the checker, read from the texture's texels.
std::set<Key> checker_colours(const Image& img) {
  std::set<Key> colours;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) colours.insert(key(img.at(x, y)));
  return colours;
}

Color mean_texel(const Image& img) {
  Color sum(0.0);
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) sum += img.at(x, y);
  return sum / double(img.width() * img.height());
}

TEST(shading_texture, TheCheckerHasTwoColours) {
  const Scene scene = textured_plane(10.0, 6.0).build();
  ASSERT_EQ(scene.textures.size(), 1u);
  const Image& img = scene.textures[0].image;
  ASSERT_EQ(img.width(), 512);
  ASSERT_EQ(img.height(), 512);
  EXPECT_EQ(checker_colours(img).size(), 2u);
  // Squares of 32: texels (0,0) and (32,0) differ, (0,0) and (31,31) and (32,32) agree.
  EXPECT_NE(img.at(0, 0), img.at(32, 0));
  EXPECT_EQ(img.at(0, 0), img.at(31, 31));
  EXPECT_EQ(img.at(0, 0), img.at(32, 32));
}

TEST(shading_texture, NearestSamplerReturnsExactTexels) {
  const Scene scene = textured_plane(10.0, 6.0).build();
  const Image& img = scene.textures[0].image;
  const TextureSampler nearest(scene, TextureFilter::nearest);
  // At texel centres: that texel. v runs bottom to top, so row y is at v = 1 - (y + 0.5) / 512.
  for (int y = 0; y < 512; y += 7) {
    for (int x = 0; x < 512; x += 5) {
      const Vec2 uv{(x + 0.5) / 512.0, 1.0 - (y + 0.5) / 512.0};
      ASSERT_EQ(nearest.sample(0, uv, 0.5), img.at(x, y)) << x << " " << y;
      ASSERT_EQ(nearest.nearest_texel(0, uv), std::make_pair(x, y));
      // Coordinates repeat outside [0, 1].
      ASSERT_EQ(nearest.sample(0, uv + Vec2(3.0, -2.0), 0.5), img.at(x, y)) << x << " " << y;
    }
  }
  // Anywhere, whatever the footprint: one of the two colours.
  const std::set<Key> colours = checker_colours(img);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> any(-3.0, 3.0), fp(0.0, 1.0);
  for (int k = 0; k < 10000; ++k)
    ASSERT_TRUE(colours.count(key(nearest.sample(0, {any(rng), any(rng)}, fp(rng)))));
}

TEST(shading_texture, MipmapSamplerAveragesOverTheFootprint) {
  const Scene scene = textured_plane(10.0, 6.0).build();
  const Image& img = scene.textures[0].image;
  const Color mean = mean_texel(img);
  const TextureSampler mip(scene, TextureFilter::mipmap);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> any(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    // A footprint of a quarter of the texture covers 4 x 4 squares: their average.
    const Color c = mip.sample(0, {any(rng), any(rng)}, 0.25);
    for (int ch = 0; ch < 3; ++ch) ASSERT_NEAR(c[ch], mean[ch], 0.02) << k;
  }
  // A footprint far below a texel, at the centre of a square: that square's colour.
  for (const auto& [sx, sy] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{5, 9}}) {
    const int x = 32 * sx + 16, y = 32 * sy + 16;
    const Color c = mip.sample(0, {x / 512.0, 1.0 - y / 512.0}, 1e-4);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(c[ch], img.at(x, y)[ch], 2e-3) << sx << " " << sy;
  }
}

// The texel the nearest filter should show at ground point p of a plane of side `size`
// centred at the origin; nullopt when p is within 1e-6 texel of a texel boundary.
std::optional<Color> texel_under(const Image& img, const Vec3& p, double size) {
  const double u = (p.x + size / 2) / size, v = (size / 2 - p.z) / size;
  const double tx = u * img.width(), ty = (1.0 - v) * img.height();
  if (std::abs(tx - std::round(tx)) < 1e-6 || std::abs(ty - std::round(ty)) < 1e-6)
    return std::nullopt;
  return img.at(int(tx), int(ty));
}

TEST(shading_texture, NearestRenderShowsTheTexelUnderEachPixel) {
  constexpr double size = 6.0;
  const Scene scene = textured_plane(10.0, size).build();
  const Image& img = scene.textures[0].image;
  const std::set<Key> colours = checker_colours(img);
  RenderOptions o;
  o.stage = Stage::shading;
  o.texture_filter = TextureFilter::nearest;
  o.threads = 2;
  const Image image = test::render(scene, o);
  int on_plane = 0, wrong = 0;
  std::set<Key> seen;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Vec3 p = test::ground_point(scene, x, y);
      const Color got = image.at(x, y);
      if (std::max(std::abs(p.x), std::abs(p.z)) > size / 2 - 1e-6) {
        if (std::max(std::abs(p.x), std::abs(p.z)) > size / 2 + 1e-6 && got != scene.background)
          ++wrong;  // beside the plane: the background
        continue;
      }
      ++on_plane;
      seen.insert(key(got));
      EXPECT_TRUE(colours.count(key(got))) << x << " " << y << " " << test::str(got);
      if (const auto want = texel_under(img, p, size); want && got != *want && ++wrong <= 5)
        ADD_FAILURE() << "pixel " << x << ", " << y << ": " << test::str(got) << " expected "
                      << test::str(*want);
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(on_plane, 1000);
  EXPECT_EQ(seen.size(), 2u);
}

TEST(shading_texture, MipmapAtAGreatDistanceIsTheAverage) {
  // The camera 83 units above a plane 9.7 wide: the plane covers ~7.5 x 7.5 pixels, and each
  // pixel's footprint (83/64 = 1.3 units, 0.134 of the texture) spans about two squares. The
  // odd sizes keep the nearest filter's samples from landing in step with the squares.
  constexpr double size = 9.7;
  const Scene scene = textured_plane(83.0, size).build();
  const Image& img = scene.textures[0].image;
  const Color mean = mean_texel(img);
  const double pixel = 83.0 / 64.0;
  auto interior = [&](const Vec3& p) {
    return std::max(std::abs(p.x), std::abs(p.z)) < size / 2 - pixel;
  };
  auto stats = [&](TextureFilter filter, Color* avg) {
    RenderOptions o;
    o.stage = Stage::shading;
    o.texture_filter = filter;
    o.threads = 2;
    const Image image = test::render(scene, o);
    std::vector<double> values;
    Color sum(0.0);
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        if (interior(test::ground_point(scene, x, y))) {
          values.push_back(image.at(x, y).r);
          sum += image.at(x, y);
        }
    *avg = sum / double(values.size());
    double m = 0.0, var = 0.0;
    for (double v : values) m += v;
    m /= values.size();
    for (double v : values) var += (v - m) * (v - m);
    EXPECT_GT(values.size(), 20u);
    return var / values.size();
  };
  Color nearest_avg, mip_avg;
  const double nearest_var = stats(TextureFilter::nearest, &nearest_avg);
  const double mip_var = stats(TextureFilter::mipmap, &mip_avg);
  // Nearest picks one colour or the other: a variance of the order of (difference / 2)^2.
  const double half = (img.at(0, 0).r - img.at(32, 0).r) / 2;
  EXPECT_GT(nearest_var, 0.3 * half * half);
  // Mipmap: every interior pixel close to the mean of the two colours.
  EXPECT_LT(mip_var, 0.01 * nearest_var);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(mip_avg[ch], mean[ch], 0.03) << ch;
}

}  // namespace
}  // namespace raystep
