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
  const auto angle = finite_range(-1e6, 1e6);
  const auto distance = finite_range(-limits::kMaxCoordinate, limits::kMaxCoordinate);
  auto number = [&](const char* name, double& value, const char* help,
                    const CLI::Validator& range) {
    app.add_option(name, value, help)->check(range)->group(g);
  };
  app.add_option("--object", m.objects, "Object to move (by name; repeat; default: all)")->group(g);
  number("--scale", m.scale, "Scale the objects", finite_range(1e-6, 1e6));
  number("--rotate-x", m.rotate_x, "Rotate the objects about OX, degrees", angle);
  number("--rotate-y", m.rotate_y, "Rotate the objects about OY, degrees", angle);
  number("--rotate-z", m.rotate_z, "Rotate the objects about OZ, degrees", angle);
  app.add_option("--translate", m.translate, "Move the objects by X,Y,Z")
      ->expected(3)
      ->delimiter(',')
      ->check(distance)
      ->group(g);
  app.add_flag("--move-lights", m.move_lights, "Move the lights with the objects")->group(g);
  number("--turn-right", m.turn_right, "Turn the camera right (negative: left), degrees", angle);
  number("--turn-up", m.turn_up, "Turn the camera up (negative: down), degrees", angle);
  number("--roll", m.roll, "Roll the camera clockwise, degrees", angle);
  number("--move-right", m.move_right, "Move the camera right (negative: left)", distance);
  number("--move-up", m.move_up, "Move the camera up (negative: down)", distance);
  number("--move-forward", m.move_forward, "Move the camera forward (negative: back)", distance);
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
