#pragma once
// The large meshes of the side-by-side benchmark (bench/compare.cpp): the Stanford bunny of
// glmark2 (69,666 triangles) set on a mirror floor under one light, and the same bunny
// subdivided to reach millions of triangles without changing the picture. Each split puts new
// vertices on the old triangles (midpoints, or the centroid), so the surface stays where it
// was; the normals of new vertices are the normalised means of their corners' normals.
#include <cstddef>
#include <string>

namespace raystep::bench {

enum class BunnyLevel {
  original,         // 69,666 triangles
  quarter_million,  // one midpoint split: 4 x, 278,664
  million,          // two midpoint splits: 16 x, 1,114,656
  three_million,    // two midpoint splits, then one centroid split: 48 x, 3,343,968
};

struct BunnyFiles {
  std::string name;        // e.g. "bunny-1.1M"
  std::string scene_json;  // the raystep scene (absolute path)
  size_t triangles = 0;    // in the whole scene, the floor's two included
};

// Writes FOLDER/NAME.ply (binary, little-endian: float positions and normals, int indices)
// and FOLDER/NAME.json (the scene: 800x600, the mirror floor, one omni light), unless both
// are already there from an earlier run.
BunnyFiles write_bunny_on_mirror(const std::string& folder, BunnyLevel level);

}  // namespace raystep::bench
