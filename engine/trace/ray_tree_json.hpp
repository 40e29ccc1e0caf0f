#pragma once
// The ray tree's file form, version 1 (docs/ray-tree-format.md, docs/ray-tree.schema.json).
// A file holds a header (the scene's lights, objects, materials and, when the sphere tree was
// used, its spheres, exported once so that visits can name them by id) and then one record
// per pixel. Pixels are streamed: each is written as soon as it is traced, so a large region
// never sits in memory, and the file appears under its name only when complete.
#include <fstream>
#include <memory>
#include <string>

#include "accel/accelerator.hpp"
#include "render/options.hpp"
#include "scene/scene.hpp"
#include "trace/ray_tree.hpp"

namespace raystep {

constexpr int kRayTreeFormatVersion = 1;

struct TraceHeader {
  std::string scene_file;
  RenderOptions options;
  std::string accel_name;
  std::string command;  // the command line that made the file, to replay it
};

class TempFile;

class RayTreeWriter {
 public:
  RayTreeWriter(const std::string& path, const Scene& scene, const Accelerator& accel,
                const TraceHeader& header);
  ~RayTreeWriter();

  // One pixel: its value (as the renderer stores it) and the tree of each sample.
  void write_pixel(int x, int y, const Color& value, const std::vector<RayTree>& samples);
  // Closes the document and renames the file into place; returns its size in bytes.
  uint64_t finish();

  uint64_t rays_written() const { return rays_; }

 private:
  std::string path_;
  std::unique_ptr<TempFile> temp_;
  std::ofstream out_;
  const Scene& scene_;
  bool first_pixel_ = true;
  uint64_t rays_ = 0;
};

}  // namespace raystep
