#include "shading/vertex_color.hpp"

namespace raystep {

Color interpolated_vertex_color(const Scene& scene, uint32_t triangle, double u, double v) {
  if (scene.vertex_colors.empty()) return Color(1.0);
  const auto& t = scene.triangles[triangle];
  const Color a(scene.vertex_colors[t.v[0]]), b(scene.vertex_colors[t.v[1]]),
      c(scene.vertex_colors[t.v[2]]);
  if (a == b && b == c) return a;  // exactly: an object without colours keeps C to the bit
  return (1.0 - u - v) * a + u * b + v * c;
}

}  // namespace raystep
