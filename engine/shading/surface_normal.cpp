#include "shading/surface_normal.hpp"

namespace raystep {

Vec3 interpolated_normal(const Scene& scene, uint32_t triangle, double u, double v) {
  const auto& t = scene.triangles[triangle];
  const Vec3 n = (1.0 - u - v) * scene.vertices[t.v[0]].normal + u * scene.vertices[t.v[1]].normal +
                 v * scene.vertices[t.v[2]].normal;
  const double len = glm::length(n);
  return len > 0.0 ? n / len : glm::normalize(scene.face_normal(triangle));
}

Vec2 interpolated_uv(const Scene& scene, uint32_t triangle, double u, double v) {
  const auto& t = scene.triangles[triangle];
  return (1.0 - u - v) * scene.vertices[t.v[0]].uv + u * scene.vertices[t.v[1]].uv +
         v * scene.vertices[t.v[2]].uv;
}

}  // namespace raystep
