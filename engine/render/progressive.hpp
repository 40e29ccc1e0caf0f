#pragma once
// Progressive rendering for the live mode (docs/live.md): the image first in coarse blocks, then
// finer, each pass tracing only the pixels no earlier pass traced, so that the whole costs what
// one render_image costs and a change to the scene shows within a fraction of it.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>

#include "accel/accelerator.hpp"
#include "core/image.hpp"
#include "render/options.hpp"
#include "render/tracer.hpp"
#include "scene/scene.hpp"
#include "shading/texture.hpp"

namespace raystep {

// Block sizes of the passes, coarse to fine. A pass of block b traces, for every b x b block of
// the image, its top-left pixel unless an earlier pass traced it, and paints the block's
// not-yet-final pixels with it; the pass of block 1 leaves every pixel exactly as render_image.
inline constexpr std::array<int, 4> kProgressiveBlocks = {8, 4, 2, 1};

struct ProgressivePass {
  int block;           // this pass's block size
  const Image& image;  // the whole image as it now stands
  double seconds;      // since render_progressive began
  bool last;           // block == 1: the image is final
  int64_t traced = 0;  // pixels this pass traced (the first pass: ceil(w/8) * ceil(h/8))
  RayCounts counts;    // the rays this pass cast
};

// Renders in passes (threads: options.threads, TBB as render_image); calls on_pass after each
// complete pass, from the calling thread. Returns false if `cancel` became true before the
// last pass (on_pass is then not called again). The final image equals render_image's bit for bit.
bool render_progressive(const Scene& scene, const Accelerator& accel, const RenderOptions& options,
                        const TextureSampler& textures, const std::atomic<bool>& cancel,
                        const std::function<void(const ProgressivePass&)>& on_pass);

}  // namespace raystep
