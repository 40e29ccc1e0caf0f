#include "scene_moves.hpp"

#include "common_options.hpp"
#include "scene/limits.hpp"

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

}  // namespace raystep::cli
