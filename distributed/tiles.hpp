#pragma once
// The unit of work raystep-mpi hands out: a tile of the image, and what a rank sends back for
// it. Pure data, no MPI, so that the suite tests it without mpirun.
#include <cstdint>
#include <vector>

#include "render/tracer.hpp"

namespace raystep::distributed {

// Columns x0..x1-1 and rows y0..y1-1.
struct Tile {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

// The image cut into tiles of side x side pixels (smaller at the right and bottom edges), row
// of tiles after row, top first: the order rank 0 hands them out in.
std::vector<Tile> image_tiles(int width, int height, int side);

struct PixelPlace {
  int32_t x = 0, y = 0;
};

// A tile's pixels as rendered: the image's floats (RGB, row by row within the tile), the rays
// it cost, and its pixels that came out NaN, infinite or negative.
struct TileResult {
  int32_t tile = 0;
  std::vector<float> rgb;
  RayCounts counts;
  std::vector<PixelPlace> bad_pixels;
};

std::vector<unsigned char> pack_tile_result(const TileResult& result);
TileResult unpack_tile_result(const std::vector<unsigned char>& bytes);

}  // namespace raystep::distributed
