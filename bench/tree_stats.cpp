// raystep-bench tree SCENE.json: the bounding-sphere tree of a scene, level by level (lesson 7),
// and what the camera's primary rays cost through it, against brute force and the BVH.
#include <cstdio>
#include <iostream>

#include "accel/brute_force.hpp"
#include "accel/bvh.hpp"
#include "accel/sphere_tree.hpp"
#include "bench_common.hpp"
#include "bench_programs.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"

namespace raystep::bench {

int run_tree(const std::string& path) {
  const SceneDescription d = load_scene_description(path);
  const Scene scene = build_scene(d);
  const size_t n = scene.triangles.size();
  const double t0 = now();
  const SphereTree tree(scene, TriangleTest::frame, true);
  const double build = now() - t0;
  const SphereTree original(scene, TriangleTest::frame, false);
  const auto& st = tree.stats();
  std::printf("%s: %zu triangles\n", path.c_str(), n);
  std::printf(
      "sphere tree: %zu nodes, %zu leaves, depth %d, largest leaf %zu triangles, built in %.1f "
      "ms\n",
      st.nodes, st.leaves, st.depth, st.largest_leaf, build * 1e3);
  std::printf("  level  nodes  big triangles kept at the level's nodes\n");
  for (size_t level = 0; level < st.nodes_per_level.size(); ++level) {
    std::printf("  %5zu  %5zu  %zu\n", level, st.nodes_per_level[level], st.big_per_level[level]);
  }
  const auto& root = tree.nodes().front();
  std::printf(
      "root sphere: centre (%.3g, %.3g, %.3g), radius %.3g; big there means radius > %.3g\n",
      root.center.x, root.center.y, root.center.z, root.radius, root.radius / 4);

  // The camera's primary rays through each accelerator.
  const auto queries = primary_queries(scene.camera);
  const BruteForce brute(scene, TriangleTest::frame);
  const Bvh bvh(scene);
  struct Row {
    const char* name;
    const Accelerator* accel;
    size_t stride;
  };
  const Row rows[] = {{"brute force", &brute, n > 2000 ? 16u : 1u},
                      {"spheres, original order", &original, 1},
                      {"spheres, nearest first", &tree, 1},
                      {"bvh (boxes)", &bvh, 1}};
  std::printf("primary rays (%dx%d):\n  %-24s %12s %12s %10s\n", scene.camera.width,
              scene.camera.height, "accelerator", "volumes/ray", "triangles/ray", "Mrays/s");
  for (const auto& r : rows) {
    const BatchResult b = run_nearest(*r.accel, queries, r.stride);
    const double rays = double((queries.size() + r.stride - 1) / r.stride);
    std::printf("  %-24s %12.1f %12.1f %10.3f\n", r.name, b.counts.nodes / rays,
                b.counts.triangles / rays, rays / b.seconds / 1e6);
  }
  return 0;
}

}  // namespace raystep::bench
