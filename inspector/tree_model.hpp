#pragma once
// What the inspector knows of a ray-tree file (docs/ray-tree.schema.json): its header and the
// recorded pixels, as plain data. The rays reuse the engine's records (trace/ray_tree.hpp), so
// a pixel read from the file and a pixel traced afresh by the engine look the same from here on.
// No JSON and no VTK in this header.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "render/options.hpp"
#include "scene/camera.hpp"
#include "scene/light.hpp"
#include "trace/ray_tree.hpp"

namespace raystep::inspect {

struct TreeSphere {
  Vec3 center{0.0};
  double radius = 0.0;
  int level = 0;
  uint32_t first_child = 0, child_count = 0;
  size_t triangle_count = 0;  // the node's own triangles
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

// One primary ray's recursion. rays[i].id == i; RayStart::frame is not filled from a file, the
// frame's rows are kept in `frames` (shown in the panel).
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
  std::string path;     // the file read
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
  std::vector<TreeSphere> spheres;
  std::vector<PixelTree> pixels;
};

// Names a ray in a pixel: which sample (0 without --aa) and its id.
struct NodeRef {
  int sample = 0;
  int id = 0;
  friend bool operator==(const NodeRef&, const NodeRef&) = default;
};

}  // namespace raystep::inspect
