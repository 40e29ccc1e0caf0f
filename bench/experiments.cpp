// raystep-bench experiments: the three timing experiments of the original coursework (SPEC 9),
// for brute force, the bounding-sphere tree and the BVH. Each point is a whole render (stage
// shadows: primary rays and shadow feelers to one light, diffuse material, depth 5), one
// thread, with the build of the hierarchy timed apart.
//   1. sparse small triangles filling the view: time against count (claim: log-shaped);
//   2. one 40,000-triangle object moving away: time against covered area (claim: linear);
//   3. random large triangles in a bounded volume: time against count (claim: about 100x
//      slower than test 1; the hierarchy barely helps).
// Series are cut where a point would take too long (brute force above a few thousand
// triangles), so the whole run stays within a few minutes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <numbers>

#include "accel/bvh.hpp"
#include "accel/factory.hpp"
#include "accel/sphere_tree.hpp"
#include "bench_common.hpp"
#include "bench_programs.hpp"
#include "render/renderer.hpp"
#include "scene/random_triangles_scene.hpp"
#include "shading/texture.hpp"

namespace raystep::bench {

namespace {

struct Series {
  std::string name;
  AccelKind kind;
  bool nearest_first;
};

const std::vector<Series> kSeries = {
    {"brute", AccelKind::brute, true},
    {"spheres_original", AccelKind::spheres, false},
    {"spheres", AccelKind::spheres, true},
    {"bvh", AccelKind::bvh, true},
};

struct Point {
  double build = 0, render = 0;
  uint64_t rays = 0;
  double covered = 0;  // fraction of pixels whose primary ray hits
  double nodes_per_ray = 0, tris_per_ray = 0;
};

// Renders the scene with one accelerator, one thread, stage shadows; `scale` > 1 renders at
// 1/scale of the pixels (same view) and multiplies the time back (brute force on big scenes).
// A render under 2 s is repeated, and the fastest of three kept.
Point measure(const Scene& scene_in, const Series& s, int scale = 1) {
  Scene scaled;
  const Scene* scene = &scene_in;
  if (scale > 1) {
    scaled = scene_in;
    scaled.camera.width /= scale;
    scaled.camera.height /= scale;
    scene = &scaled;
  }
  Point p;
  const double t0 = now();
  auto accel = build_accelerator(s.kind, *scene, TriangleTest::frame, s.nearest_first);
  p.build = now() - t0;
  RenderOptions o;
  o.stage = Stage::shadows;
  o.threads = 1;
  o.accel = s.kind;
  o.sphere_tree_nearest_first = s.nearest_first;
  const TextureSampler textures(*scene, o.texture_filter);
  // The best of three renders when they are quick (the machine is shared), else one.
  RenderStats st;
  render_image(*scene, *accel, o, textures, &st);
  for (int again = 0; again < 2 && st.seconds < 2.0; ++again) {
    RenderStats next;
    render_image(*scene, *accel, o, textures, &next);
    if (next.seconds < st.seconds) st = next;
  }
  p.render = st.seconds * scale * scale;
  p.rays = st.counts.total() * scale * scale;
  const double rays = std::max<double>(1.0, double(st.counts.total()));
  p.nodes_per_ray = st.counts.traversal.nodes / rays;
  p.tris_per_ray = st.counts.traversal.triangles / rays;
  return p;
}

// The fraction of pixels whose primary ray hits something (found with a BVH).
double covered_fraction(const Scene& scene) {
  if (scene.triangles.empty()) return 0.0;
  const Bvh bvh(scene);
  const auto queries = primary_queries(scene.camera);
  size_t hits = 0;
  TraversalCounts c;
  for (const auto& q : queries) hits += bvh.nearest(q, c, nullptr).has_value();
  return double(hits) / queries.size();
}

// Test 1: n triangles of fixed size (edge about 0.004) at uniformly random places in the cube
// [-1, 1]^3, randomly oriented. At a million triangles the mean gap is 0.02, five times the
// triangles' size; the camera sees the whole cube. Test 3: n large triangles, each corner within
// 0.6 of a centre uniformly in [-1, 1]^3: from a few dozen on, triangles are bigger than the gaps
// between them. Both are the engine's generator (scene/random_triangles_scene.hpp), which the
// live mode's built-in scene and the accelerator tests use too.
std::vector<std::array<Vec3, 3>> sparse_small(size_t n, unsigned seed) {
  return random_triangles(int(n), seed, {.kind = RandomTriangleKind::sparse_small});
}

std::vector<std::array<Vec3, 3>> random_large(size_t n, unsigned seed) {
  return random_triangles(int(n), seed, {.kind = RandomTriangleKind::large});
}

// Test 2: a closed lumpy ball of exactly 40,000 triangles (200 segments x 100 bands of quads,
// the two pole bands as fans), radius about 1, at the origin.
Scene lumpy_ball(int width, int height) {
  const int segments = 200, bands = 101;  // 2 * 200 * (101 - 1) = 40,000 triangles
  std::vector<Vec3> p;
  auto radius = [](double theta, double phi) {
    return 1.0 + 0.08 * std::sin(5 * theta) * std::cos(7 * phi) +
           0.04 * std::sin(13 * phi + 2 * theta);
  };
  auto point = [&](int band, int seg) {
    const double theta = std::numbers::pi * band / bands;  // 0 at the north pole
    const double phi = 2 * std::numbers::pi * seg / segments;
    const double r = radius(theta, phi);
    return Vec3(r * std::sin(theta) * std::cos(phi), r * std::cos(theta),
                r * std::sin(theta) * std::sin(phi));
  };
  std::vector<std::array<Vec3, 3>> tris;
  const Vec3 north = point(0, 0), south = point(bands, 0);
  for (int s = 0; s < segments; ++s) {
    const int s1 = (s + 1) % segments;
    tris.push_back({north, point(1, s1), point(1, s)});
    for (int b = 1; b < bands - 1; ++b) {
      const Vec3 a = point(b, s), c = point(b, s1), d = point(b + 1, s), e = point(b + 1, s1);
      tris.push_back({a, c, e});
      tris.push_back({a, e, d});
    }
    tris.push_back({point(bands - 1, s), point(bands - 1, s1), south});
  }
  // Shared corners: the soup's vertices are recomputed identically, so edges match exactly.
  return triangle_soup_scene(tris, Vec3(0, 0, 4), Vec3(0), width, height);
}

std::string experiment_header() {
  return "accel,x,triangles,build_s,render_s,rays,mrays_per_s,covered,nodes_per_ray,triangles_per_"
         "ray";
}

struct Runner {
  const Options& opt;
  double cap;  // seconds: a series stops once a point takes longer than this
  Json summary = Json::object();

  void row(Csv& csv, const std::string& accel, double x, size_t tris, const Point& p) {
    csv.row({accel, fmt(x, 6), std::to_string(tris), fmt(p.build), fmt(p.render),
             std::to_string(p.rays), fmt(p.rays / std::max(1e-9, p.render) / 1e6), fmt(p.covered),
             fmt(p.nodes_per_ray), fmt(p.tris_per_ray)});
    std::printf(
        "    %-17s x=%-9s %8zu tris  build %7.3f s  render %8.3f s  covered %5.1f%%  %.1f "
        "nodes/ray\n",
        accel.c_str(), fmt(x, 4).c_str(), tris, p.build, p.render, 100 * p.covered,
        p.nodes_per_ray);
    std::fflush(stdout);
  }

  // Experiments 1 and 3: time against count.
  Json by_count(const std::string& file, const std::vector<size_t>& counts,
                const std::function<std::vector<std::array<Vec3, 3>>(size_t)>& make,
                const Vec3& eye) {
    Csv csv(opt.out + "/" + file, {experiment_header()});
    std::map<std::string, bool> stopped;
    std::map<std::string, double> last;
    Json out = Json::object();
    for (size_t n : counts) {
      Scene scene = triangle_soup_scene(make(n), eye, Vec3(0), 800, 600);
      const double covered = covered_fraction(scene);
      for (const auto& s : kSeries) {
        if (stopped[s.name]) continue;
        // Predict from the last point (time grows at most linearly in the count).
        if (last.count(s.name) && s.kind != AccelKind::bvh && last[s.name] * 3.2 > cap) {
          stopped[s.name] = true;
          continue;
        }
        Point p = measure(scene, s);
        p.covered = covered;
        row(csv, s.name, double(n), n, p);
        out[s.name]["triangles"].push_back(n);
        out[s.name]["render_s"].push_back(p.render);
        out[s.name]["build_s"].push_back(p.build);
        last[s.name] = p.render;
        if (p.render > cap) stopped[s.name] = true;
      }
    }
    return out;
  }
};

}  // namespace

int run_experiments(const Options& opt) {
  Runner run{opt, opt.quick ? 2.0 : 25.0};
  const bool all = opt.only.empty();
  Json summary;
  std::cout
      << "experiments (SPEC 9): whole renders, 800x600, stage shadows, one light, one thread\n";

  if (all || opt.only == "1") {
    std::cout << "  test 1: sparse small triangles\n";
    std::vector<size_t> counts = {0, 10, 100, 1000, 3000, 10000, 30000, 100000, 300000, 1000000};
    if (opt.quick) counts = {0, 100, 1000, 10000};
    Json j = run.by_count(
        "experiment1.csv", counts, [](size_t n) { return sparse_small(n, 1); }, Vec3(0, 0, 3.2));
    summary["test1"] = j;
  }
  if (all || opt.only == "2") {
    std::cout << "  test 2: a 40,000-triangle ball moving away\n";
    Csv csv(opt.out + "/experiment2.csv", {experiment_header()});
    Scene ball = lumpy_ball(800, 600);
    std::vector<double> distances = {2.2, 2.6, 3.2, 4, 5, 6.5, 8.5, 11, 15, 20};
    if (opt.quick) distances = {2.2, 5, 15};
    Json j = Json::object();
    for (double d : distances) {
      ball.camera.position = Vec3(0, 0, d);
      ball.camera.forward = Vec3(0, 0, -1);
      ball.lights[0].position = Vec3(3, 5, d);
      const double covered = covered_fraction(ball);
      for (const auto& s : kSeries) {
        // Brute force: 40,000 tests per ray; at 1/10 of the pixels (80x60, same view), x100.
        const bool brute = s.kind == AccelKind::brute;
        if (brute && opt.quick) continue;
        if (brute && d != distances.front() && d != distances[distances.size() / 2] &&
            d != distances.back())
          continue;
        Point p = measure(ball, s, brute ? 10 : 1);
        p.covered = covered;
        run.row(csv, s.name + (brute ? "_80x60_x100" : ""), covered, ball.triangles.size(), p);
        j[s.name]["covered"].push_back(covered);
        j[s.name]["render_s"].push_back(p.render);
      }
    }
    // The claim: linear. A straight-line fit of time against covered area, and how well it fits.
    for (auto& [name, v] : j.items()) {
      const auto& xs = v["covered"];
      const auto& ys = v["render_s"];
      const size_t n = xs.size();
      if (n < 3) continue;
      double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
      for (size_t i = 0; i < n; ++i) {
        const double x = xs[i], y = ys[i];
        sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
      }
      const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
      const double intercept = (sy - slope * sx) / n;
      const double r = (n * sxy - sx * sy) / std::sqrt((n * sxx - sx * sx) * (n * syy - sy * sy));
      v["fit_seconds_at_zero"] = intercept;
      v["fit_seconds_per_full_screen"] = slope;
      v["fit_r2"] = r * r;
    }
    summary["test2"] = j;
  }
  if (all || opt.only == "3") {
    std::cout << "  test 3: random large triangles\n";
    std::vector<size_t> counts = {10, 30, 100, 300, 1000, 3000, 10000, 30000, 100000};
    if (opt.quick) counts = {10, 100, 300};
    Json j = run.by_count(
        "experiment3.csv", counts, [](size_t n) { return random_large(n, 3); }, Vec3(0, 0, 4.2));
    summary["test3"] = j;
  }

  // Test 3 against test 1 at the same counts (the original: about 100x slower).
  if (summary.contains("test1") && summary.contains("test3")) {
    Json ratio = Json::object();
    for (const auto& s : kSeries) {
      const auto& a = summary["test1"][s.name];
      const auto& b = summary["test3"][s.name];
      if (a.is_null() || b.is_null()) continue;
      for (size_t i = 0; i < b["triangles"].size(); ++i) {
        for (size_t k = 0; k < a["triangles"].size(); ++k) {
          if (a["triangles"][k] == b["triangles"][i]) {
            ratio[s.name][std::to_string(size_t(b["triangles"][i]))] =
                double(b["render_s"][i]) / double(a["render_s"][k]);
          }
        }
      }
    }
    summary["test3_over_test1"] = ratio;
  }
  summary["load_average_at_end"] = load_average();
  summary["settings"] =
      "800x600, stage shadows, 1 omni light, diffuse, depth 5, 1 thread; build timed apart";
  // Merge with what other runs of single experiments recorded.
  Json merged = Json::object();
  {
    std::ifstream in(opt.out + "/summary.json");
    Json all_json;
    if (in) {
      try {
        in >> all_json;
        if (all_json.contains("experiments")) merged = all_json["experiments"];
      } catch (...) {
      }
    }
  }
  for (auto& [k, v] : summary.items()) merged[k] = v;
  update_summary(opt.out, "experiments", merged);
  std::cout << "  wrote " << opt.out << "/experiment{1,2,3}.csv and summary.json (experiments)\n";
  return 0;
}

}  // namespace raystep::bench
