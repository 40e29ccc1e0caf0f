#pragma once
// Helpers shared by the benchmark programs (bench/README.md): clocks, memory, the scenes the
// benchmarks use, ray batches, CSV files and the summary file bench/results/summary.json.
#include <array>
#include <chrono>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "accel/accel_kind.hpp"
#include "accel/accelerator.hpp"
#include "render/options.hpp"
#include "scene/scene.hpp"

namespace raystep::bench {

using Json = nlohmann::ordered_json;

inline double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The largest resident set of this process so far, in bytes (getrusage).
size_t peak_rss_bytes();
// The resident set now, in bytes (/proc/self/statm).
size_t current_rss_bytes();

// The 1-minute load average (/proc/loadavg): how busy the machine was.
double load_average();

// What the scene's own arrays take: vertices, triangles, materials, objects (not textures).
size_t scene_bytes(const Scene& scene);

// Where the repository is (the benchmarks read scenes/ and write bench/results/).
std::string source_dir();

// ---- scenes ----------------------------------------------------------------------------

// The Stanford bunny of glmark2 (69,666 triangles), alone, framed to fill most of an image of
// the given size, lit by one omni light; diffuse material.
Scene bunny_scene(int width, int height);
constexpr const char* kBunnyPath = "/usr/share/glmark2/models/bunny.obj";

// The bunny simplified by vertex clustering (corners snapped to the mean of their grid cell)
// to about `target` triangles: the "smaller mesh" brute force can afford at 800x600.
Scene small_bunny_scene(int width, int height, size_t target);

// A scene of unconnected triangles (each its own three vertices), one diffuse material, one
// omni light, the camera at `eye` looking at `target`.
Scene triangle_soup_scene(const std::vector<std::array<Vec3, 3>>& tris, const Vec3& eye,
                          const Vec3& target, int width, int height);

// A subdivided icosahedron of radius 1 (20 * 4^levels triangles) at the origin, framed.
Scene sphere_scene(int levels, int width, int height);

// Points the camera at the bounding box of the scene so that it fills `fill` of the height.
void frame_scene(Scene& scene, double fill);

// ---- rays ----------------------------------------------------------------------------------

// The primary ray of each pixel centre, with its frame, as the tracer forms them (row by row).
std::vector<RayQuery> primary_queries(const Camera& camera);

// A query from a world ray (its frame built the way the tracer builds one).
RayQuery make_query(const Vec3& origin, const Vec3& direction, double t_max);

// Incoherent rays: for each primary ray (in pixel order) that hits, one ray from the hit
// point, lifted off the surface as the tracer lifts it, in a uniformly random direction of
// the hemisphere on the side the primary ray came from. Cycled until there are `count`.
std::vector<RayQuery> incoherent_queries(const Scene& scene, const Accelerator& accel,
                                         const std::vector<RayQuery>& primary, size_t count,
                                         unsigned seed);

// Runs nearest() over the queries once; returns seconds and the number of hits.
struct BatchResult {
  double seconds = 0.0;
  size_t hits = 0;
  TraversalCounts counts;
};
BatchResult run_nearest(const Accelerator& accel, const std::vector<RayQuery>& queries,
                        size_t stride = 1);

// ---- output --------------------------------------------------------------------------------

// A CSV file with a header row; values are written as given.
class Csv {
 public:
  Csv(const std::string& path, const std::vector<std::string>& header);
  void row(const std::vector<std::string>& values);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};
std::string fmt(double v, int digits = 4);

// Replaces summary[key] in <dir>/summary.json (creating the file), keeping other benchmarks.
void update_summary(const std::string& dir, const std::string& key, const Json& value);

// Measures a function's wall time: the smallest of `repeats` runs (the least disturbed by the
// other work on a shared machine).
double best_of(int repeats, const std::function<void()>& fn);

// Builds the accelerator and reports its build time.
std::unique_ptr<Accelerator> build_timed(AccelKind kind, const Scene& scene, bool nearest_first,
                                         double* seconds);

}  // namespace raystep::bench
