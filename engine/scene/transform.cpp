#include "scene/transform.hpp"

#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "scene/limits.hpp"

namespace raystep {

glm::dmat4 transform_matrix(const Transform& steps) {
  glm::dmat4 m(1.0);
  for (const auto& s : steps) {
    const double a = glm::radians(s.degrees);
    glm::dmat4 step(1.0);
    switch (s.kind) {
      case TransformStep::Kind::scale:
        step = glm::scale(step, s.value);
        break;
      case TransformStep::Kind::rotate_x:
        step = glm::rotate(step, a, Vec3(1, 0, 0));
        break;
      case TransformStep::Kind::rotate_y:
        step = glm::rotate(step, a, Vec3(0, 1, 0));
        break;
      case TransformStep::Kind::rotate_z:
        step = glm::rotate(step, a, Vec3(0, 0, 1));
        break;
      case TransformStep::Kind::translate:
        step = glm::translate(step, s.value);
        break;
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
  // Scale steps that shrink an object past the range of a double leave normals that are not
  // numbers; the builder then makes them from the triangles instead.
  if (mesh.has_normals) {
    for (const auto& v : mesh.vertices) {
      if (!std::isfinite(v.normal.x + v.normal.y + v.normal.z)) mesh.has_normals = false;
    }
  }
}

void apply_transform(const glm::dmat4& m, Light& light) {
  light.position = Vec3(m * glm::dvec4(light.position, 1.0));
  const Vec3 d = glm::dmat3(m) * light.direction;
  if (glm::length(d) > 0.0) light.direction = glm::normalize(d);
}

namespace {
bool within_limit(const Vec3& p) {
  // Written so that NaN fails too.
  return std::abs(p.x) <= limits::kMaxCoordinate && std::abs(p.y) <= limits::kMaxCoordinate &&
         std::abs(p.z) <= limits::kMaxCoordinate;
}

[[noreturn]] void outside(const Vec3& p, const std::string& what, const std::string& file,
                          const std::string& place) {
  char found[128];
  std::snprintf(found, sizeof found, "%s at (%.4g, %.4g, %.4g)", what.c_str(), p.x, p.y, p.z);
  throw InputError(file, place,
                   "positions within +-1e9 world units once the transform steps (and the scene "
                   "move) are applied",
                   found);
}
}  // namespace

void check_world_extent(const Mesh& mesh, const std::string& file, const std::string& place) {
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!within_limit(mesh.vertices[i].position)) {
      outside(mesh.vertices[i].position, "vertex " + std::to_string(i), file, place);
    }
  }
}

void check_world_extent(const Light& light, const std::string& file, const std::string& place) {
  if (!within_limit(light.position)) outside(light.position, "the light", file, place);
}

}  // namespace raystep
