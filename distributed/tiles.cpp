#include "tiles.hpp"

#include <algorithm>

#include "byte_message.hpp"

namespace raystep::distributed {

std::vector<Tile> image_tiles(int width, int height, int side) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += side)
    for (int x = 0; x < width; x += side)
      tiles.push_back({x, y, std::min(x + side, width), std::min(y + side, height)});
  return tiles;
}

std::vector<unsigned char> pack_tile_result(const TileResult& r) {
  ByteWriter w;
  w.put(r.tile);
  w.put(r.counts);
  w.put_all(r.bad_pixels);
  w.put_all(r.rgb);
  return w.bytes();
}

TileResult unpack_tile_result(const std::vector<unsigned char>& bytes) {
  ByteReader in(bytes);
  TileResult r;
  r.tile = in.get<int32_t>();
  r.counts = in.get<RayCounts>();
  r.bad_pixels = in.get_all<PixelPlace>();
  r.rgb = in.get_all<float>();
  return r;
}

}  // namespace raystep::distributed
