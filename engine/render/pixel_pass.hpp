#pragma once
// One pass over a grid of the image's pixels, spread over TBB threads in 16x16 tiles of the
// grid: the loop render_image runs once over every pixel, and render_progressive once per block
// size (render/progressive.hpp). Both trace a pixel with Tracer::pixel and nothing else, so a
// pixel is the same bit for bit whichever traced it.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/image.hpp"
#include "render/options.hpp"
#include "render/renderer.hpp"
#include "render/tracer.hpp"

namespace raystep {

// The threads a render runs on: options.threads, or every core when it is 0.
int render_threads(const RenderOptions& options);

// Which pixels a pass traces: (i * step, j * step) for every grid point (i, j) inside the image.
struct PixelGrid {
  int step = 1;
  // Not the grid points with i and j both even: the pass of block 2 * step traced them.
  bool skip_coarser = false;
  // Paint each traced pixel's step x step block (cut at the image's edges) with its colour,
  // not only the pixel.
  bool paint_blocks = false;
};

struct PixelPassResult {
  RayCounts counts;
  int64_t traced = 0;  // pixels traced
  // Pixels whose value was NaN, infinite or negative, in no particular order.
  std::vector<std::pair<int, int>> bad_pixels;
  bool complete = true;  // false: control.cancel stopped it before every tile was done
};

// control.progress, if set, is told rows of the image's height in proportion to the pixels
// traced, of those the pass has to trace.
PixelPassResult trace_pixel_pass(const Tracer& tracer, int threads, const PixelGrid& grid,
                                 Image& image, const RenderControl& control = {});

}  // namespace raystep
