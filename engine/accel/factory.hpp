#pragma once
// Builds the accelerator of a given kind over a scene.
#include <memory>

#include "accel/accel_kind.hpp"
#include "accel/accelerator.hpp"

namespace raystep {

// `test` is the triangle test of the brute-force and sphere-tree searches (the BVH and Embree
// have their own); `nearest_first` orders the sphere tree's children (lesson 7). `threads`
// bounds the BVH's build as `--threads` bounds the render (0: every core), so that a
// one-thread run is one thread from the command to the file.
std::unique_ptr<Accelerator> build_accelerator(AccelKind kind, const Scene& scene,
                                               TriangleTest test, bool nearest_first,
                                               int threads = 0);

// Whether this build has Embree.
bool have_embree();

}  // namespace raystep
