#include "scene/moves.hpp"

#include <algorithm>
#include <numbers>

#include "core/error.hpp"
#include "scene/camera.hpp"
#include "scene/transform.hpp"

namespace raystep {

bool SceneMoves::moves_objects() const {
  return scale != 1.0 || rotate_x != 0 || rotate_y != 0 || rotate_z != 0 || translate.size() == 3;
}

bool SceneMoves::moves_camera() const {
  return turn_right != 0 || turn_up != 0 || roll != 0 || move_right != 0 || move_up != 0 ||
         move_forward != 0;
}

void apply_moves(const SceneMoves& m, SceneDescription& d) {
  Transform steps;
  if (m.scale != 1.0) steps.push_back({TransformStep::Kind::scale, Vec3(m.scale), 0});
  if (m.rotate_x != 0) steps.push_back({TransformStep::Kind::rotate_x, Vec3(0.0), m.rotate_x});
  if (m.rotate_y != 0) steps.push_back({TransformStep::Kind::rotate_y, Vec3(0.0), m.rotate_y});
  if (m.rotate_z != 0) steps.push_back({TransformStep::Kind::rotate_z, Vec3(0.0), m.rotate_z});
  if (m.translate.size() == 3) {
    steps.push_back(
        {TransformStep::Kind::translate, {m.translate[0], m.translate[1], m.translate[2]}, 0});
  }
  for (const auto& name : m.objects) {
    const bool known = std::any_of(d.objects.begin(), d.objects.end(),
                                   [&](const ObjectDescription& o) { return o.name == name; });
    if (!known)
      throw InputError("command line", "--object", "the name of an object in the scene",
                       "\"" + name + "\"");
  }
  if (!steps.empty()) {
    for (auto& o : d.objects) {
      const bool chosen = m.objects.empty() ||
                          std::find(m.objects.begin(), m.objects.end(), o.name) != m.objects.end();
      if (chosen) o.transform.insert(o.transform.end(), steps.begin(), steps.end());
    }
    if (m.move_lights) {
      const auto matrix = transform_matrix(steps);
      for (auto& l : d.lights) apply_transform(matrix, l.light);
    }
  }
  if (m.moves_camera()) {
    constexpr double deg = std::numbers::pi / 180.0;
    Camera c = make_camera(d.camera);
    c.turn_right(m.turn_right * deg);
    c.turn_up(m.turn_up * deg);
    c.roll(m.roll * deg);
    c.move(m.move_right, m.move_up, m.move_forward);
    d.camera.position = c.position;
    d.camera.look_at.reset();
    d.camera.direction = c.forward;
    d.camera.up = c.up;
  }
}

}  // namespace raystep
