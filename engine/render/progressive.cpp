#include "render/progressive.hpp"

#include <chrono>

#include "render/pixel_pass.hpp"

namespace raystep {

namespace {

// skip_coarser leaves out the points of the pass before, which it takes to be the grid of twice
// the step: each block is half the one before, down to 1.
constexpr bool blocks_halve() {
  for (size_t k = 1; k < kProgressiveBlocks.size(); ++k)
    if (kProgressiveBlocks[k] * 2 != kProgressiveBlocks[k - 1]) return false;
  return kProgressiveBlocks.back() == 1;
}
static_assert(blocks_halve());

}  // namespace

bool render_progressive(const Scene& scene, const Accelerator& accel, const RenderOptions& options,
                        const TextureSampler& textures, const std::atomic<bool>& cancel,
                        const std::function<void(const ProgressivePass&)>& on_pass) {
  const auto start = std::chrono::steady_clock::now();
  Image image(scene.camera.width, scene.camera.height);
  const Tracer tracer(scene, accel, options, textures);
  const int threads = render_threads(options);
  RenderControl control;
  control.cancel = &cancel;
  for (size_t k = 0; k < kProgressiveBlocks.size(); ++k) {
    if (cancel.load()) return false;
    const int block = kProgressiveBlocks[k];
    // The first pass traces every block's top-left pixel; each later one the pixels of its grid
    // that the one before (block * 2) did not trace, so no pixel is traced twice.
    PixelGrid grid;
    grid.step = block;
    grid.skip_coarser = k > 0;
    grid.paint_blocks = block > 1;
    const PixelPassResult pass = trace_pixel_pass(tracer, threads, grid, image, control);
    if (!pass.complete || cancel.load()) return false;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (on_pass) {
      ProgressivePass p{block, image, seconds, block == 1};
      p.traced = pass.traced;
      p.counts = pass.counts;
      on_pass(p);
    }
  }
  return true;
}

}  // namespace raystep
