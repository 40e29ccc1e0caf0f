#pragma once
// The ray tree's file form, version 2 (docs/ray-tree-format.md, docs/ray-tree.schema.json),
// as JSON text or as CBOR (the same document in binary), chosen by the output's extension
// (tree_format.hpp). A file holds a header (the scene's lights, objects, materials, and what
// it keeps of the sphere tree), one record per pixel, and then the spheres, each once, so
// that visits can name them by id: by default only those the recorded rays tested and their
// ancestors. Pixels are streamed: each is written as soon as it is traced, so a large region
// never sits in memory, and the file appears under its name only when complete. Read back by
// tree_reader.hpp.
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "accel/accelerator.hpp"
#include "render/options.hpp"
#include "scene/scene.hpp"
#include "trace/ray_tree.hpp"
#include "trace/tree_format.hpp"

namespace raystep {

struct TraceHeader {
  std::string scene_file;
  RenderOptions options;
  std::string accel_name;
  std::string command;  // the command line that made the file, to replay it
  SphereTreeContent spheres = SphereTreeContent::tested;  // --sphere-tree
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
  uint64_t spheres_written() const { return spheres_; }
  TreeEncoding encoding() const { return encoding_; }

 private:
  void write_spheres();

  std::string path_;
  TreeEncoding encoding_;
  const Accelerator& accel_;
  SphereTreeContent sphere_content_;
  std::vector<bool> tested_;  // per sphere, with --sphere-tree tested: a recorded ray tested it
  std::unique_ptr<TempFile> temp_;
  std::ofstream out_;
  const Scene& scene_;
  bool first_pixel_ = true;
  uint64_t rays_ = 0, spheres_ = 0;
};

}  // namespace raystep
