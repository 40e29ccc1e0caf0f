#pragma once
// A scene of n small triangles scattered at random through the cube [-1, 1]^3, each its own
// three vertices: the accelerator tests' hard case, where boxes and spheres overlap everywhere
// and no hierarchy can lean on a mesh's shape. Sizes are 10^log_size for log_size uniform in
// [log_size_lo, log_size_hi); the camera looks at the cube from (0.2, 0.3, 3.5). The triangles
// are the engine's generator's (scene/random_triangles_scene.hpp, kind log_sized).
#include "scene/build.hpp"
#include "scene/random_triangles_scene.hpp"
#include "scene/scene.hpp"

namespace raystep::test {

inline Scene random_triangles_scene(int n, unsigned seed, double log_size_lo, double log_size_hi,
                                    int width, int height) {
  RandomTriangleOptions o;
  o.kind = RandomTriangleKind::log_sized;
  o.log_size_lo = log_size_lo;
  o.log_size_hi = log_size_hi;
  o.eye = Vec3(0.2, 0.3, 3.5);
  o.width = width;
  o.height = height;
  return build_scene(raystep::random_triangles_scene(n, seed, o));
}

}  // namespace raystep::test
