#include "scene/description.hpp"

namespace raystep {

Camera make_camera(const CameraDescription& d) {
  Camera c;
  c.position = d.position;
  c.forward = d.look_at ? *d.look_at - d.position : *d.direction;
  c.up = d.up;
  c.orthonormalise();
  c.screen_distance = d.screen_distance;
  c.screen_width = d.screen_width;
  c.width = d.width;
  c.height = d.height;
  return c;
}

}  // namespace raystep
