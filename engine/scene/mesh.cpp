#include "scene/mesh.hpp"

namespace raystep {

void compute_area_weighted_normals(Mesh& mesh) {
  for (auto& v : mesh.vertices) v.normal = Vec3(0.0);
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]].position;
    const Vec3& b = mesh.vertices[t[1]].position;
    const Vec3& c = mesh.vertices[t[2]].position;
    const Vec3 n = glm::cross(b - a, c - a);  // |n| = 2 * area
    for (uint32_t i : t) mesh.vertices[i].normal += n;
  }
  for (auto& v : mesh.vertices) {
    const double len = glm::length(v.normal);
    v.normal = len > 0.0 ? v.normal / len : Vec3(0.0, 0.0, 1.0);
  }
  mesh.has_normals = true;
}

}  // namespace raystep
