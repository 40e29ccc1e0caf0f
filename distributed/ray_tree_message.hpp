#pragma once
// A traced pixel as bytes between ranks: its value and the ray tree of each sample, every field
// of every record (render/ray_observer.hpp), so that rank 0 writes the same tree as if it had
// traced the pixel itself. Pure data, no MPI, tested by the suite without mpirun.
#include <vector>

#include "core/color.hpp"
#include "trace/ray_tree.hpp"

namespace raystep::distributed {

struct PixelTrees {
  int x = 0, y = 0;
  Color value{0.0};
  std::vector<RayTree> samples;
};

std::vector<unsigned char> pack_pixel_trees(const PixelTrees& pixel);
PixelTrees unpack_pixel_trees(const std::vector<unsigned char>& bytes);

}  // namespace raystep::distributed
