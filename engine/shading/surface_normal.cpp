#include "shading/surface_normal.hpp"

#include "plugins/plug_ins.hpp"

namespace raystep {

Vec3 interpolate_normal(const Vec3& na, const Vec3& nb, const Vec3& nc, double u, double v) {
  const Vec3 n = (1.0 - u - v) * na + u * nb + v * nc;
  const double len = glm::length(n);
  return len > 0.0 ? n / len : Vec3(0.0);
}

Vec2 interpolate_uv(const Vec2& ta, const Vec2& tb, const Vec2& tc, double u, double v) {
  return (1.0 - u - v) * ta + u * tb + v * tc;
}

Vec3 interpolated_normal(const Scene& scene, uint32_t triangle, double u, double v) {
  const auto& t = scene.triangles[triangle];
  const Vec3 n =
      plugged::interpolate_normal(scene.vertices[t.v[0]].normal, scene.vertices[t.v[1]].normal,
                                  scene.vertices[t.v[2]].normal, u, v);
  return n != Vec3(0.0) ? n : glm::normalize(scene.face_normal(triangle));
}

Vec2 interpolated_uv(const Scene& scene, uint32_t triangle, double u, double v) {
  const auto& t = scene.triangles[triangle];
  return plugged::interpolate_uv(scene.vertices[t.v[0]].uv, scene.vertices[t.v[1]].uv,
                                 scene.vertices[t.v[2]].uv, u, v);
}

}  // namespace raystep
