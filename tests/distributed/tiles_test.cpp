// The units of raystep-mpi's render (distributed/tiles.hpp): the tiles cover the image once,
// and a tile's result arrives as it left, every float bit for bit.
#include "tiles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace raystep::distributed {
namespace {

TEST(ImageTiles, CoverEveryPixelOnceInRowsOfTiles) {
  // 40x20 in tiles of 16: columns 0-15, 16-31, 32-39; rows 0-15, 16-19.
  const auto tiles = image_tiles(40, 20, 16);
  ASSERT_EQ(tiles.size(), 6u);
  EXPECT_EQ(tiles[2].x0, 32);
  EXPECT_EQ(tiles[2].x1, 40);
  EXPECT_EQ(tiles[3].y0, 16);
  EXPECT_EQ(tiles[3].y1, 20);
  EXPECT_EQ(tiles[5].width() * tiles[5].height(), 8 * 4);
  std::vector<int> covered(40 * 20, 0);
  for (const auto& t : tiles)
    for (int y = t.y0; y < t.y1; ++y)
      for (int x = t.x0; x < t.x1; ++x) ++covered[y * 40 + x];
  for (int c : covered) EXPECT_EQ(c, 1);
}

TEST(TileResult, ArrivesBitForBit) {
  TileResult r;
  r.tile = 41;
  // Values that a decimal copy would change: the smallest float, a negative zero, NaN.
  r.rgb = {0.1f,  std::numeric_limits<float>::denorm_min(),
           -0.0f, std::numeric_limits<float>::quiet_NaN(),
           1e30f, 0.5f};
  r.counts.by_kind = {1, 2, 3, 4};
  r.counts.traversal = {5, 6};
  r.bad_pixels = {{7, 8}};
  const TileResult back = unpack_tile_result(pack_tile_result(r));
  EXPECT_EQ(back.tile, 41);
  ASSERT_EQ(back.rgb.size(), r.rgb.size());
  EXPECT_EQ(std::memcmp(back.rgb.data(), r.rgb.data(), r.rgb.size() * sizeof(float)), 0);
  EXPECT_TRUE(std::signbit(back.rgb[2]));
  EXPECT_EQ(back.counts.total(), 10u);
  EXPECT_EQ(back.counts.traversal.triangles, 6u);
  ASSERT_EQ(back.bad_pixels.size(), 1u);
  EXPECT_EQ(back.bad_pixels[0].y, 8);
}

TEST(TileResult, ATruncatedMessageIsAnError) {
  TileResult r;
  r.rgb = {1, 2, 3};
  auto bytes = pack_tile_result(r);
  bytes.pop_back();
  EXPECT_THROW(unpack_tile_result(bytes), std::runtime_error);
}

}  // namespace
}  // namespace raystep::distributed
