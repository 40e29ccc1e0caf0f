#include "scene/random_triangles_scene.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace raystep {

std::vector<std::array<Vec3, 3>> random_triangles(int count, uint32_t seed,
                                                  const RandomTriangleOptions& options) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<Vec3, 3>> out;
  out.reserve(size_t(std::max(0, count)));
  switch (options.kind) {
    case RandomTriangleKind::sparse_small: {
      std::normal_distribution<double> g;
      while (int(out.size()) < count) {
        const Vec3 c(u(rng), u(rng), u(rng));
        // An equilateral triangle of circumradius r in a random plane.
        Vec3 a(g(rng), g(rng), g(rng)), b(g(rng), g(rng), g(rng));
        a = glm::normalize(a);
        b = glm::normalize(b - glm::dot(a, b) * a);
        const double r = 0.0025;
        std::array<Vec3, 3> t;
        for (int k = 0; k < 3; ++k) {
          const double phi = 2 * std::numbers::pi * k / 3;
          t[k] = c + r * (std::cos(phi) * a + std::sin(phi) * b);
        }
        out.push_back(t);
      }
      break;
    }
    case RandomTriangleKind::large:
      while (int(out.size()) < count) {
        const Vec3 c(u(rng), u(rng), u(rng));
        std::array<Vec3, 3> t;
        for (auto& v : t) v = c + 0.6 * Vec3(u(rng), u(rng), u(rng));
        if (glm::length(glm::cross(t[1] - t[0], t[2] - t[0])) < 1e-3) continue;
        out.push_back(t);
      }
      break;
    case RandomTriangleKind::log_sized: {
      std::uniform_real_distribution<double> log_size(options.log_size_lo, options.log_size_hi);
      while (int(out.size()) < count) {
        const Vec3 c(u(rng), u(rng), u(rng));
        const double s = std::pow(10.0, log_size(rng));
        std::array<Vec3, 3> t;
        for (int k = 0; k < 3; ++k) t[k] = c + s * Vec3(u(rng), u(rng), u(rng));
        out.push_back(t);
      }
      break;
    }
  }
  return out;
}

SceneDescription random_triangles_scene(int count, uint32_t seed,
                                        const RandomTriangleOptions& options) {
  InlineMesh mesh;
  for (const auto& t : random_triangles(count, seed, options)) {
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), t.begin(), t.end());
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  SceneDescription d;
  // The experiments' look (bench/experiments.cpp): a flat diffuse surface, one omni light.
  d.background = Color(0.1, 0.1, 0.15);
  d.ambient = Color(0.2);
  MaterialDescription m;
  m.material.name = "m";
  m.material.color = Color(0.8, 0.75, 0.7);
  m.material.ka = 0.2;
  m.material.kd = 0.7;
  m.material.ks = 0.1;
  m.material.phong = 20;
  m.material.smooth = false;
  d.materials.push_back(m);
  ObjectDescription o;
  o.name = "triangles";
  o.geometry = std::move(mesh);
  o.material = "m";
  d.objects.push_back(std::move(o));
  LightDescription l;
  l.name = "light";
  l.light.intensity = Color(0.9);
  l.light.position = options.eye + Vec3(3, 5, 0);
  d.lights.push_back(l);
  d.camera.position = options.eye;
  d.camera.look_at = Vec3(0.0);
  d.camera.width = options.width;
  d.camera.height = options.height;
  return d;
}

}  // namespace raystep
