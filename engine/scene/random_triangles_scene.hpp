#pragma once
// The parametric built-in scene of the coursework's timing experiments (coursework §9;
// docs/experiments.md): triangles scattered at random through the cube [-1, 1]^3, each its own
// three vertices, drawn from one seeded generator so that the bench, the tests and the live mode
// (raystep-inspect --live, its built-in "figure") make the same triangles from the same numbers.
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "scene/description.hpp"

namespace raystep {

enum class RandomTriangleKind {
  // Test 1: equilateral, circumradius 0.0025 (edge about 0.004), randomly oriented: the gaps
  // are much larger than the triangles.
  sparse_small,
  // Test 3: each corner within 0.6 of its centre (per axis), nearly flat ones redrawn: from a
  // few dozen on, the triangles are bigger than the gaps between them.
  large,
  // The accelerator tests' hard case: each corner within s of its centre (per axis),
  // s = 10^x with x uniform in [log_size_lo, log_size_hi).
  log_sized,
};

struct RandomTriangleOptions {
  RandomTriangleKind kind = RandomTriangleKind::sparse_small;
  double log_size_lo = -3.0, log_size_hi = -0.3;  // log_sized only
  // The camera looks from `eye` at the origin; the image is width x height.
  Vec3 eye{0.0, 0.0, 3.2};
  int width = 800, height = 600;
};

// `count` triangles, their centres uniform in [-1, 1]^3 (std::mt19937_64 seeded with `seed`).
std::vector<std::array<Vec3, 3>> random_triangles(int count, uint32_t seed,
                                                  const RandomTriangleOptions& options = {});

// The same triangles as a scene: one object "triangles" (an inline mesh, one diffuse flat
// material "m"), one omni light above and to the right of the eye, the camera as the options say.
SceneDescription random_triangles_scene(int count, uint32_t seed,
                                        const RandomTriangleOptions& options = {});

}  // namespace raystep
