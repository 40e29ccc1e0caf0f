#include "scene_moves.hpp"

#include <algorithm>
#include <numbers>

#include "common_options.hpp"
#include "core/error.hpp"
#include "scene/limits.hpp"
#include "scene/transform.hpp"

namespace raystep::cli {

void add_move_options(CLI::App& app, SceneMoves& m) {
  const std::string g = "Scene and camera moves";
  // The same bounds as the scene file's (scene/limits.hpp), so --save-scene never writes a
  // scene that raystep would refuse to load.
  // finite_range, not CLI::Range, which lets NaN through.
  const auto kAngle = finite_range(-1e6, 1e6);
  const auto kDistance = finite_range(-limits::kMaxCoordinate, limits::kMaxCoordinate);
  app.add_option("--object", m.objects, "Object to move (by name; repeat; default: all)")->group(g);
  app.add_option("--scale", m.scale, "Scale the objects")->check(finite_range(1e-6, 1e6))->group(g);
  app.add_option("--rotate-x", m.rotate_x, "Rotate the objects about OX, degrees")
      ->check(kAngle)
      ->group(g);
  app.add_option("--rotate-y", m.rotate_y, "Rotate the objects about OY, degrees")
      ->check(kAngle)
      ->group(g);
  app.add_option("--rotate-z", m.rotate_z, "Rotate the objects about OZ, degrees")
      ->check(kAngle)
      ->group(g);
  app.add_option("--translate", m.translate, "Move the objects by X,Y,Z")
      ->expected(3)
      ->delimiter(',')
      ->check(kDistance)
      ->group(g);
  app.add_flag("--move-lights", m.move_lights, "Move the lights with the objects")->group(g);
  app.add_option("--turn-right", m.turn_right, "Turn the camera right (negative: left), degrees")
      ->check(kAngle)
      ->group(g);
  app.add_option("--turn-up", m.turn_up, "Turn the camera up (negative: down), degrees")
      ->check(kAngle)
      ->group(g);
  app.add_option("--roll", m.roll, "Roll the camera clockwise, degrees")->check(kAngle)->group(g);
  app.add_option("--move-right", m.move_right, "Move the camera right (negative: left)")
      ->check(kDistance)
      ->group(g);
  app.add_option("--move-up", m.move_up, "Move the camera up (negative: down)")
      ->check(kDistance)
      ->group(g);
  app.add_option("--move-forward", m.move_forward, "Move the camera forward (negative: back)")
      ->check(kDistance)
      ->group(g);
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
  const bool camera_moves = m.turn_right != 0 || m.turn_up != 0 || m.roll != 0 ||
                            m.move_right != 0 || m.move_up != 0 || m.move_forward != 0;
  if (camera_moves) {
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

}  // namespace raystep::cli
