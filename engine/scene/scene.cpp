#include "scene/scene.hpp"

namespace raystep {

Vec3 Scene::face_normal(uint32_t triangle) const {
  const Vec3 a = vertex(triangle, 0), b = vertex(triangle, 1), c = vertex(triangle, 2);
  return glm::cross(b - a, c - a);
}

}  // namespace raystep
