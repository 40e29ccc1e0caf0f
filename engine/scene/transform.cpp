#include "scene/transform.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace raystep {

glm::dmat4 transform_matrix(const Transform& steps) {
  glm::dmat4 m(1.0);
  for (const auto& s : steps) {
    const double a = glm::radians(s.degrees);
    glm::dmat4 step(1.0);
    switch (s.kind) {
      case TransformStep::Kind::scale: step = glm::scale(step, s.value); break;
      case TransformStep::Kind::rotate_x: step = glm::rotate(step, a, Vec3(1, 0, 0)); break;
      case TransformStep::Kind::rotate_y: step = glm::rotate(step, a, Vec3(0, 1, 0)); break;
      case TransformStep::Kind::rotate_z: step = glm::rotate(step, a, Vec3(0, 0, 1)); break;
      case TransformStep::Kind::translate: step = glm::translate(step, s.value); break;
    }
    m = step * m;  // later steps act on the result of earlier ones
  }
  return m;
}

void apply_transform(const glm::dmat4& m, Mesh& mesh) {
  const glm::dmat3 normal_matrix = glm::inverseTranspose(glm::dmat3(m));
  for (auto& v : mesh.vertices) {
    v.position = Vec3(m * glm::dvec4(v.position, 1.0));
    if (mesh.has_normals) {
      const Vec3 n = normal_matrix * v.normal;
      const double len = glm::length(n);
      if (len > 0.0) v.normal = n / len;
    }
  }
}

void apply_transform(const glm::dmat4& m, Light& light) {
  light.position = Vec3(m * glm::dvec4(light.position, 1.0));
  const Vec3 d = glm::dmat3(m) * light.direction;
  if (glm::length(d) > 0.0) light.direction = glm::normalize(d);
}

}  // namespace raystep
