#pragma once
// The showcase scene at 100x75 pixels, built once per test process: every kind of ray (mirror,
// glass, shadows through glass, the sphere tree) in a scene small enough to trace quickly.
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "support/paths.hpp"

namespace raystep::test {

inline const Scene& small_showcase() {
  static const Scene scene = [] {
    SceneDescription d = load_scene_description(source_path("scenes/showcase.json"));
    d.camera.width = 100;
    d.camera.height = 75;
    return build_scene(d);
  }();
  return scene;
}

}  // namespace raystep::test
