#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>

#include "accel/factory.hpp"
#include "render/pixel_pass.hpp"

namespace raystep {

AccelKind resolve_accel(const RenderOptions& o) {
  if (o.accel != AccelKind::automatic) return o.accel;
  switch (o.stage) {
    case Stage::primary:
    case Stage::frames:
      return AccelKind::brute;  // lessons 1-2 test every triangle
    case Stage::hierarchies:
      return AccelKind::spheres;
    default:
      return AccelKind::bvh;
  }
}

std::unique_ptr<Accelerator> make_accelerator(const Scene& scene, const RenderOptions& o) {
  const TriangleTest test = Tracer::triangle_test_for(o.stage);
  return build_accelerator(resolve_accel(o), scene, test, o.sphere_tree_nearest_first, o.threads);
}

Image render_image(const Scene& scene, const Accelerator& accel, const RenderOptions& options,
                   const TextureSampler& textures, RenderStats* stats,
                   const RenderControl& control) {
  Image image(scene.camera.width, scene.camera.height);
  const Tracer tracer(scene, accel, options, textures);
  const auto start = std::chrono::steady_clock::now();
  // Every pixel, once: the grid of step 1 (render/pixel_pass.hpp).
  PixelPassResult pass =
      trace_pixel_pass(tracer, render_threads(options), PixelGrid{}, image, control);
  if (stats) {
    stats->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->counts = pass.counts;
    std::sort(pass.bad_pixels.begin(), pass.bad_pixels.end());
    stats->bad_pixels = std::move(pass.bad_pixels);
    stats->cancelled = control.cancel && control.cancel->load();
  }
  return image;
}

}  // namespace raystep
