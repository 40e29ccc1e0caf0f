// raystep-bench render: the showcase, whole renders, raystep against POV-Ray (bench/README.md).
// raystep renders scenes/showcase.json (shadows, reflections, refraction, depth 5, no
// anti-aliasing, 800x600); POV-Ray renders the same scene exported by raystep-pov-export as
// mesh2 objects, with -D +Q8 -A +WT1 (no display, quality 8, no anti-aliasing, one thread).
// Each program runs three times; the fastest run counts (the machine is shared). Both run as
// children through raystep-bench-spawn (bench/child_process.hpp), which measures each alone.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>

#include "accel/factory.hpp"
#include "bench_common.hpp"
#include "bench_programs.hpp"
#include "child_process.hpp"
#include "core/image.hpp"
#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "shading/texture.hpp"

namespace raystep::bench {

namespace {

namespace fs = std::filesystem;

// "rendered 800x600 in 1.23 s with bvh: ..." -> 1.23
double raystep_seconds(const std::string& out) {
  std::smatch m;
  if (std::regex_search(out, m, std::regex(R"(rendered \d+x\d+ in ([0-9.]+) s)")))
    return std::stod(m[1]);
  return NAN;
}

// POV-Ray's statistics: "Parse Time: ... (0.399 seconds)", "Trace Time: ... (1.549 seconds)".
double pov_seconds(const std::string& out, const std::string& what) {
  std::smatch m;
  if (std::regex_search(out, m, std::regex(what + R"( Time:[^(]*\(([0-9.]+) seconds\))")))
    return std::stod(m[1]);
  return NAN;
}

double mean_abs_difference(const std::string& a, const std::string& b) {
  try {
    const Image x = read_image(a), y = read_image(b);
    if (x.width() != y.width() || x.height() != y.height()) return NAN;
    double sum = 0;
    for (size_t i = 0; i < x.data().size(); ++i) sum += std::abs(x.data()[i] - y.data()[i]);
    return sum / x.data().size();
  } catch (...) {
    return NAN;
  }
}

}  // namespace

int run_render(const Options& opt) {
  const std::string root = source_dir();
  const std::string scene = root + "/scenes/showcase.json";
  const std::string out = fs::absolute(opt.out).string();
  const int repeats = opt.quick ? 1 : 3;
  std::cout << "render: scenes/showcase.json 800x600, depth 5, shadows, no AA\n";
  Csv csv(out + "/render.csv",
          {"program", "threads", "run", "wall_s", "render_s", "parse_s", "max_rss_mb"});

  struct Best {
    double wall = INFINITY, render = INFINITY, parse = INFINITY, rss = 0;
  };
  // 1 and 2 threads in turn, so that a burst of other work falls on both alike.
  Best one, two;
  for (int i = 0; i < repeats; ++i) {
    for (int threads : {1, 2}) {
      const ChildRun r =
          run_child({opt.raystep, "render", scene, "-o", out + "/showcase-raystep.png", "--threads",
                     std::to_string(threads)},
                    root, out + "/raystep.log");
      if (r.exit_code != 0) throw std::runtime_error("raystep failed:\n" + r.output);
      const double s = raystep_seconds(r.output);
      csv.row({"raystep", std::to_string(threads), std::to_string(i), fmt(r.wall_s), fmt(s), "",
               fmt(r.max_rss_mb)});
      Best& b = threads == 1 ? one : two;
      b.wall = std::min(b.wall, r.wall_s);
      b.render = std::min(b.render, s);
      b.rss = std::max(b.rss, r.max_rss_mb);
    }
  }
  for (int threads : {1, 2}) {
    const Best& b = threads == 1 ? one : two;
    std::printf("  raystep, %d thread%s: render %.3f s, whole run %.3f s, peak rss %.0f MB\n",
                threads, threads > 1 ? "s" : "", b.render, b.wall, b.rss);
  }

  Json j;
  j["load_average"] = load_average();
  j["scene"] = "scenes/showcase.json, 800x600, depth 5, shadows, no AA";
  j["raystep_command"] = "raystep render scenes/showcase.json -o showcase-raystep.png --threads 1";
  j["raystep_1_thread_render_s"] = one.render;
  j["raystep_1_thread_wall_s"] = one.wall;
  j["raystep_2_threads_render_s"] = two.render;
  j["raystep_2_threads_wall_s"] = two.wall;
  j["raystep_peak_rss_mb"] = one.rss;
  j["speedup_2_threads"] = one.render / two.render;
  Json targets;
  targets["speedup_2_threads"] = {{"measured", one.render / two.render},
                                  {"target", 1.9},
                                  {"met", one.render / two.render >= 1.9}};

  if (!on_path("povray")) {
    std::cout << "  povray is not installed: no comparison (apt-get install povray)\n";
    j["povray"] = nullptr;
  } else {
    const ChildRun e =
        run_child({opt.exporter, scene, out + "/showcase.pov"}, root, out + "/export.log");
    if (e.exit_code != 0) throw std::runtime_error("raystep-pov-export failed:\n" + e.output);
    Best pov;
    for (int i = 0; i < repeats; ++i) {
      const ChildRun r =
          run_child({"povray", "-D", "+Q8", "-A", "+WT1", "+W800", "+H600", "+Ishowcase.pov",
                     "+Oshowcase-povray.png", "+FN8", "File_Gamma=1.0"},
                    out, out + "/povray.log");
      if (r.exit_code != 0) throw std::runtime_error("povray failed:\n" + r.output);
      const double trace = pov_seconds(r.output, "Trace"), parse = pov_seconds(r.output, "Parse");
      csv.row({"povray", "1", std::to_string(i), fmt(r.wall_s), fmt(trace), fmt(parse),
               fmt(r.max_rss_mb)});
      pov.wall = std::min(pov.wall, r.wall_s);
      pov.render = std::min(pov.render, trace);
      pov.parse = std::min(pov.parse, parse);
      pov.rss = std::max(pov.rss, r.max_rss_mb);
    }
    std::printf(
        "  povray, 1 thread: trace %.3f s, parse %.3f s, whole run %.3f s, peak rss %.0f MB\n",
        pov.render, pov.parse, pov.wall, pov.rss);
    const double diff =
        mean_abs_difference(out + "/showcase-raystep.png", out + "/showcase-povray.png");
    j["povray_command"] =
        "povray -D +Q8 -A +WT1 +W800 +H600 +Ishowcase.pov +Oshowcase-povray.png +FN8 "
        "File_Gamma=1.0";
    j["povray_trace_s"] = pov.render;
    j["povray_parse_s"] = pov.parse;
    j["povray_wall_s"] = pov.wall;
    j["povray_peak_rss_mb"] = pov.rss;
    j["povray_over_raystep_render"] = pov.render / one.render;
    j["povray_over_raystep_wall"] = pov.wall / one.wall;
    j["mean_abs_pixel_difference"] = diff;
    targets["faster_than_povray_render"] = {{"measured", pov.render / one.render},
                                            {"target", 3.0},
                                            {"met", pov.render / one.render >= 3.0}};
    targets["faster_than_povray_wall"] = {
        {"measured", pov.wall / one.wall}, {"target", 3.0}, {"met", pov.wall / one.wall >= 3.0}};
    std::printf(
        "  povray trace / raystep render: %.2fx; whole runs: %.2fx; mean pixel difference %.3f\n",
        pov.render / one.render, pov.wall / one.wall, diff);
  }
  // The 2-thread figure means something only with both cores free: the load says whether they were.
  std::printf("  raystep 2 threads vs 1: %.2fx (target 1.9x; load average %.2f)\n",
              one.render / two.render, load_average());

  // What Phong normal interpolation costs (the original: under 3 % of the render): the
  // showcase with every material smooth, then flat, in this process, one thread, bvh.
  {
    Scene smooth = build_scene(load_scene_description(scene));
    Scene flat = smooth;
    for (auto& m : flat.materials) m.smooth = false;
    RenderOptions ro;
    ro.threads = 1;
    ro.accel = AccelKind::bvh;
    const auto accel_smooth = make_accelerator(smooth, ro), accel_flat = make_accelerator(flat, ro);
    const TextureSampler tex_smooth(smooth, ro.texture_filter), tex_flat(flat, ro.texture_filter);
    RenderStats s1, s0;
    s1.seconds = s0.seconds = INFINITY;
    for (int i = 0; i < (opt.quick ? 1 : 5); ++i) {  // in turn, the best of five each
      RenderStats a, b;
      render_image(smooth, *accel_smooth, ro, tex_smooth, &a);
      render_image(flat, *accel_flat, ro, tex_flat, &b);
      if (a.seconds < s1.seconds) s1 = a;
      if (b.seconds < s0.seconds) s0 = b;
    }
    const double per_ray_smooth = s1.seconds / s1.counts.total(),
                 per_ray_flat = s0.seconds / s0.counts.total();
    j["phong_smooth_s"] = s1.seconds;
    j["phong_flat_s"] = s0.seconds;
    j["phong_cost_fraction"] = (s1.seconds - s0.seconds) / s1.seconds;
    j["phong_cost_fraction_per_ray"] = (per_ray_smooth - per_ray_flat) / per_ray_smooth;
    std::printf(
        "  Phong normal interpolation: smooth %.3f s, flat %.3f s: %.1f %% of the render (%.1f %% "
        "per ray)\n",
        s1.seconds, s0.seconds, 100 * (s1.seconds - s0.seconds) / s1.seconds,
        100 * (per_ray_smooth - per_ray_flat) / per_ray_smooth);
  }
  j["targets"] = targets;
  update_summary(out, "render", j);
  std::cout << "  wrote " << csv.path() << " and " << out << "/summary.json (render)\n";
  return 0;
}

}  // namespace raystep::bench
