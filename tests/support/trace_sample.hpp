#pragma once
// One sample of one pixel traced with the ray-tree recorder attached: the set-up every test of
// a recorded tree repeats (accelerator, texture sampler, tracer, recorder), done once here.
#include "render/renderer.hpp"
#include "render/tracer.hpp"
#include "trace/ray_tree.hpp"

namespace raystep::test {

// The tree of the primary ray through the image point (px, py), in pixel units; the rays it
// traced are added to *counts when given.
inline RayTree trace_sample(const Scene& scene, const RenderOptions& options, double px, double py,
                            RayCounts* counts = nullptr) {
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  const Tracer tracer(scene, *accel, options, textures);
  RayTreeRecorder recorder;
  RayCounts mine;
  tracer.sample(px, py, counts ? *counts : mine, &recorder);
  return recorder.take();
}

}  // namespace raystep::test
