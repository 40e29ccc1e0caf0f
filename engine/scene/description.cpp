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
  constexpr double deg = 3.14159265358979323846 / 180.0;
  for (const CameraMove& m : d.moves) {
    switch (m.kind) {
      case CameraMove::Kind::turn_right:
        c.turn_right(m.amount * deg);
        break;
      case CameraMove::Kind::turn_up:
        c.turn_up(m.amount * deg);
        break;
      case CameraMove::Kind::roll:
        c.roll(m.amount * deg);
        break;
      case CameraMove::Kind::move_right:
        c.move(m.amount, 0, 0);
        break;
      case CameraMove::Kind::move_up:
        c.move(0, m.amount, 0);
        break;
      case CameraMove::Kind::move_forward:
        c.move(0, 0, m.amount);
        break;
    }
  }
  return c;
}

Dispersion make_dispersion(const ObjectDescription& d) {
  if (!d.dispersion) return no_dispersion(d.index());
  switch (d.dispersion->kind) {
    case DispersionDescription::Kind::abbe:
      return dispersion_from_abbe(d.index(), d.dispersion->value);
    case DispersionDescription::Kind::cauchy_b:
      return dispersion_from_cauchy_b(d.index(), d.dispersion->value);
  }
  return no_dispersion(d.index());
}

}  // namespace raystep
