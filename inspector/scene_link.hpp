#pragma once
// The inspector's use of the engine: the scene a tree was traced in, checked against the tree,
// and a tracer that traces more pixels of it exactly as `raystep trace` did (the options the
// tree records, the camera it records), so a click on the image shows that pixel's tree.
#include <memory>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "scene/scene.hpp"
#include "trace/tree_file.hpp"

namespace raystep {
class Accelerator;
class TextureSampler;
}  // namespace raystep

namespace raystep::inspect {

// Where the scene is: `override_path` (--scene) when given; else the tree's "scene", relative to
// the tree file's folder (trace/scene_reference.hpp) or, for trees written before raystep
// recorded it so, to the current folder.
// Throws InputError naming /scene (or --scene) when there is no such file.
std::string find_scene(const TreeFile& tree, const std::string& override_path);

// Loads and builds the scene, gives it the tree's camera (moves and sizes included), and checks
// that every triangle, object and light the tree names exists in it: an InputError naming the
// tree and the JSON pointer otherwise. Softer mismatches (a hit triangle whose corners moved)
// are added to `warnings`.
Scene load_scene_for(const TreeFile& tree, const std::string& scene_path,
                     std::vector<std::string>* warnings);

// Traces pixels of the scene with the tree's options; builds its accelerator on first use.
class PixelTracer {
 public:
  PixelTracer(Scene& scene, const TreeFile& tree);
  ~PixelTracer();
  PixelTracer(const PixelTracer&) = delete;
  PixelTracer& operator=(const PixelTracer&) = delete;

  // The pixel's tree, one sample per primary ray (four with --aa), as `raystep trace` records it
  // (the same function traces it: trace_pixel, trace/pixel_trace.hpp).
  PixelTree trace(int x, int y);
  // The whole image at most `max_width` pixels wide (same aspect, same options): the picture a
  // student clicks in. Returned as linear RGB like a render. Rendered with the BVH whatever the
  // tree's accelerator: every accelerator gives the same image (tests/accel), and the sphere
  // tree of stage hierarchies took most of the inspector's start.
  Image preview(int max_width);
  // Messages about the accelerator (e.g. Embree missing and the BVH used instead).
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  void ensure_ready();

  Scene& scene_;
  RenderOptions options_;
  std::unique_ptr<Accelerator> accel_;
  std::unique_ptr<TextureSampler> textures_;
  std::vector<std::string> notes_;
};

// The image file given with --image, checked to have the tree's aspect ratio.
Image read_render(const std::string& path, const TreeFile& tree);

}  // namespace raystep::inspect
