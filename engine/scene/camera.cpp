#include "scene/camera.hpp"

#include <cmath>

namespace raystep {

namespace {
// Rodrigues' rotation of v about the unit axis k by angle a.
Vec3 rotate(const Vec3& v, const Vec3& k, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0 - c);
}
}  // namespace

Ray Camera::ray_through(double px, double py) const {
  const double screen_height = screen_width * height / width;
  const double sx = (px / width - 0.5) * screen_width;    // to the right of the centre
  const double sy = (0.5 - py / height) * screen_height;  // above the centre: row 0 is the top
  const Vec3 on_screen = position + screen_distance * forward + sx * right() + sy * up;
  return Ray{position, glm::normalize(on_screen - position)};
}

void Camera::turn_right(double angle) {
  forward = rotate(forward, up, -angle);  // about up; negative is to the right (right-handed)
  orthonormalise();
}

void Camera::turn_up(double angle) {
  const Vec3 axis = right();
  forward = rotate(forward, axis, angle);
  up = rotate(up, axis, angle);
  orthonormalise();
}

void Camera::roll(double angle) {
  up = rotate(up, forward, angle);
  orthonormalise();
}

void Camera::move(double right_amount, double up_amount, double forward_amount) {
  position += right_amount * right() + up_amount * up + forward_amount * forward;
}

void Camera::orthonormalise() {
  forward = glm::normalize(forward);
  up = glm::normalize(up - glm::dot(up, forward) * forward);
}

}  // namespace raystep
