#pragma once
// Renders a whole image: the pixels are cut into 16x16 tiles that TBB hands to the threads
// (render/pixel_pass.hpp, the loop render_progressive shares).
// Each pixel depends on nothing but the scene, so the image is the same bit for bit whatever
// the number of threads or the order the tiles are done in.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "accel/accelerator.hpp"
#include "core/image.hpp"
#include "render/options.hpp"
#include "render/tracer.hpp"

namespace raystep {

struct RenderStats {
  double seconds = 0.0;
  RayCounts counts;
  // Pixels whose value was NaN, infinite or negative: an engine bug worth replaying.
  std::vector<std::pair<int, int>> bad_pixels;
  bool cancelled = false;
};

struct RenderControl {
  // Called now and then from one thread with the number of rows done, of `total`, and the
  // number of rays cast so far (all threads).
  std::function<void(int rows_done, int total, uint64_t rays_so_far)> progress;
  const std::atomic<bool>* cancel = nullptr;  // set to stop early; the image is then incomplete
};

// Chooses and builds the accelerator the options ask for (AccelKind::automatic resolved by
// the stage). Throws std::runtime_error when one was asked for that this build lacks.
std::unique_ptr<Accelerator> make_accelerator(const Scene& scene, const RenderOptions& options);
AccelKind resolve_accel(const RenderOptions& options);

Image render_image(const Scene& scene, const Accelerator& accel, const RenderOptions& options,
                   const TextureSampler& textures, RenderStats* stats = nullptr,
                   const RenderControl& control = {});

}  // namespace raystep
