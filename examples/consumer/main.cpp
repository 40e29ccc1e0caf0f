// The engine as a library: a red ball in front of a blue background, described in code, rendered
// at 9x9 pixels. Prints the version found and the centre and corner pixels.
#include <cstdio>

#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"

int main() {
  const char* text = R"({"format": "raystep-scene", "version": 1,
    "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0],
               "screen_distance": 1, "screen_width": 1, "width": 9, "height": 9},
    "background": [0, 0, 1], "ambient": [0.2, 0.2, 0.2],
    "lights": [{"name": "key", "type": "omni", "position": [2, 3, 4], "intensity": [1, 1, 1]}],
    "materials": [{"name": "red", "color": [1, 0, 0]}],
    "objects": [{"name": "ball", "material": "red",
                 "shape": {"type": "sphere", "center": [0, 0, 0], "radius": 1}}]})";
  using namespace raystep;
  const Scene scene = build_scene(parse_scene_description(text, "consumer.json"));
  const RenderOptions options;
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  const Image image = render_image(scene, *accel, options, textures);
  const Color centre = image.at(4, 4), corner = image.at(0, 0);
  std::printf("raystep %s: %dx%d, centre %.3f %.3f %.3f, corner %.3f %.3f %.3f\n",
              RAYSTEP_FOUND_VERSION, image.width(), image.height(), centre.r, centre.g, centre.b,
              corner.r, corner.g, corner.b);
}
