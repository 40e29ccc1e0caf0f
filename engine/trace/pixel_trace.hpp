#pragma once
// Tracing one pixel into ray trees: the one function that `raystep trace` (cli/trace_command.cpp)
// and the inspector's click (PixelTracer::trace) both call, so that a pixel traced by either is
// the pixel the renderer draws, with the same samples in the same order, combined the same way
// as Tracer::pixel combines them.
#include <vector>

#include "render/tracer.hpp"
#include "trace/ray_tree.hpp"
#include "trace/tree_file.hpp"

namespace raystep {

struct TracedPixel {
  int x = 0, y = 0;
  Color value{0.0};              // the pixel as the renderer computes it (before the image's float)
  std::vector<RayTree> samples;  // one tree per primary ray: 1, or 4 with `antialias`
};

// Traces pixel (x, y) with `recorder` watching; the rays traced are added to `counts`.
TracedPixel trace_pixel(const Tracer& tracer, int x, int y, bool antialias,
                        RayTreeRecorder& recorder, RayCounts& counts);

// The same pixel in the form a ray-tree file is read into (tree_reader.hpp): each ray's frame
// rows and hit triangle's corners (from `scene`) beside it, as the file records them.
PixelTree to_pixel_tree(const TracedPixel& pixel, const Scene& scene);
Sample to_sample(const RayTree& tree, const Scene& scene);

}  // namespace raystep
