// libFuzzer target: the scene loader must answer any bytes with a scene or an InputError --
// never a crash, a hang or a sanitizer report. Seeds: scenes/, lessons/, tests/bad-inputs/.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    raystep::SceneDescription d = raystep::parse_scene_description(text, "fuzz.json");
    // Building is part of loading (shapes, transforms, normals); keep it affordable: scenes
    // asking for more than a small budget of triangles are valid but not interesting here.
    for (auto& o : d.objects) {
      if (auto* f = std::get_if<raystep::MeshFile>(&o.geometry)) f->path = "/nonexistent.obj";
    }
    d.camera.width = std::min(d.camera.width, 8);
    d.camera.height = std::min(d.camera.height, 8);
    raystep::Scene s = raystep::build_scene(d);
    (void)raystep::scene_description_to_json(d);
    (void)s;
  } catch (const raystep::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
