#pragma once
// The camera of lesson 1: an eye, and a screen plane at distance h in front of it.
//
//            up
//            ^     screen (width w, height w * H / W), pixel (i, j) at its centre
//            |   +-----------------+
//            |   |  (0,0)  -> i    |
//   eye  o---|---|------> forward  |   h = screen_distance
//            |   |  j              |
//            |   +-----------------+
//
// Right-handed world; right = forward x up; image row 0 is the top (docs/camera.md).
#include "core/ray.hpp"

namespace raystep {

struct Camera {
  Vec3 position{0.0, 0.0, 5.0};
  Vec3 forward{0.0, 0.0, -1.0};  // unit
  Vec3 up{0.0, 1.0, 0.0};        // unit, perpendicular to forward
  double screen_distance = 1.0;  // h
  double screen_width = 1.0;     // w, in world units; the field of view is 2 atan(w / 2h)
  int width = 320;               // pixels
  int height = 240;

  Vec3 right() const { return glm::cross(forward, up); }

  // The primary ray through the point (px, py) of the image, in pixel units: the centre of
  // pixel (i, j) is (i + 0.5, j + 0.5). The direction is unit length.
  Ray ray_through(double px, double py) const;

  // The camera moves of the original program (SPEC 8). Angles in radians; positive turns go
  // right, up and clockwise (as seen by the camera); positive moves go right, up and forward.
  void turn_right(double angle);
  void turn_up(double angle);
  void roll(double angle);
  void move(double right_amount, double up_amount, double forward_amount);

  // Makes forward and up unit and perpendicular (up keeps its plane with forward).
  void orthonormalise();
};

}  // namespace raystep
