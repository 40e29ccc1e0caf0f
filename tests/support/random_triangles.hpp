#pragma once
// A scene of n small triangles scattered at random through the cube [-1, 1]^3, each its own
// three vertices: the accelerator tests' hard case, where boxes and spheres overlap everywhere
// and no hierarchy can lean on a mesh's shape. Sizes are 10^log_size for log_size uniform in
// [log_size_lo, log_size_hi); the camera looks at the cube from (0.2, 0.3, 3.5).
#include <cmath>
#include <random>

#include "scene/build.hpp"
#include "scene/scene.hpp"

namespace raystep::test {

inline Scene random_triangles_scene(int n, unsigned seed, double log_size_lo, double log_size_hi,
                                    int width, int height) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), log_size(log_size_lo, log_size_hi);
  InlineMesh mesh;
  for (int i = 0; i < n; ++i) {
    const Vec3 c(u(rng), u(rng), u(rng));
    const double s = std::pow(10.0, log_size(rng));
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    for (int k = 0; k < 3; ++k) mesh.vertices.push_back(c + s * Vec3(u(rng), u(rng), u(rng)));
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  SceneDescription d;
  d.materials.push_back({});
  d.materials.back().material.name = "m";
  ObjectDescription o;
  o.geometry = mesh;
  o.material = "m";
  d.objects.push_back(o);
  d.camera.position = Vec3(0.2, 0.3, 3.5);
  d.camera.look_at = Vec3(0.0);
  d.camera.width = width;
  d.camera.height = height;
  return build_scene(d);
}

}  // namespace raystep::test
