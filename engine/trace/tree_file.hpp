#pragma once
// A ray-tree file as plain data (docs/ray-tree.schema.json): its header and the recorded pixels,
// as read by tree_reader.hpp. The rays reuse the recorder's records (ray_tree.hpp), so a pixel
// read from a file and a pixel traced afresh (pixel_trace.hpp) look the same to whoever draws
// them. No JSON here.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "render/options.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "trace/ray_tree.hpp"
#include "trace/tree_format.hpp"

namespace raystep {

// One node of the sphere tree, at the index of its id. A file that lists only some spheres
// (--sphere-tree tested) leaves the others unrecorded: level -1, radius 0.
struct TreeSphere {
  Vec3 center{0.0};
  double radius = 0.0;
  int level = -1;
  uint32_t first_child = 0, child_count = 0;
  size_t triangle_count = 0;  // the node's own triangles
  bool recorded() const { return level >= 0; }
};

struct TreeObject {
  std::string name;
  double refraction_index = 1.0, attenuation = 0.0;
  uint32_t first_triangle = 0, triangle_count = 0;
};

struct TreeMaterial {
  std::string name;
  Color color{0.8};
  double ka = 0, kd = 0, ks = 0, kr = 0, kt = 0, phong = 0;
  bool smooth = true;
  std::string texture;  // "" = none
};

// One primary ray's recursion. rays[i].id == i. The frames' rows are also kept in `frames`, as
// the file writes them (shown in the panel).
struct Sample {
  Vec2 point{0.0};
  Color color{0.0};
  std::vector<RayNode> rays;
  std::vector<std::array<double, 12>> frames;
  std::vector<std::array<Vec3, 3>> vertices;  // the hit triangle's corners as recorded, per ray
};

struct PixelTree {
  int x = 0, y = 0;
  Color value{0.0};
  std::vector<Sample> samples;  // 1, or 4 with --aa
  bool traced_here = false;     // traced by the inspector (a click on the image), not read
  std::string where;            // JSON pointer of the pixel in the file ("" when traced here)
};

struct TreeFile {
  std::string path;  // the file read
  TreeEncoding encoding = TreeEncoding::json;
  int version = kRayTreeFormatVersion;
  std::string scene;    // the scene file as the tree names it
  std::string command;  // the command that wrote it
  RenderOptions options;
  std::string accel;  // as written: brute, spheres, bvh, embree
  Camera camera;      // the traced camera, image size included
  Color background{0.0}, ambient{0.0};
  std::vector<Light> lights;
  std::vector<TreeObject> objects;
  std::vector<TreeMaterial> materials;
  uint64_t triangle_count = 0;
  // Indexed by sphere id, as many as the tree had nodes, or empty when the file lists none
  // (no sphere tree was used, or --sphere-tree none): `sphere_content` says which are recorded.
  std::vector<TreeSphere> spheres;
  SphereTreeContent sphere_content = SphereTreeContent::all;
  uint32_t sphere_count = 0;  // the nodes of the tree the rays were traced with
  std::vector<PixelTree> pixels;
};

// Names a ray in a pixel: which sample (0 without --aa) and its id.
struct NodeRef {
  int sample = 0;
  int id = 0;
  friend bool operator==(const NodeRef&, const NodeRef&) = default;
};

}  // namespace raystep
