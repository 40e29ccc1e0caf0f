// raystep-bench throughput: nearest-hit queries per second, one thread, for every accelerator
// on the same rays (bench/README.md, "throughput").
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <random>

#include "accel/brute_force.hpp"
#include "accel/bvh.hpp"
#include "accel/factory.hpp"
#include "accel/sphere_tree.hpp"
#include "bench_common.hpp"
#include "bench_programs.hpp"
#include "render/renderer.hpp"
#include "shading/texture.hpp"

namespace raystep::bench {

namespace {

struct Entry {
  std::string name;
  const Accelerator* accel;
  size_t stride;  // 1 = every ray; brute force on the bunny takes a sample
};

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto p = line.find(':');
      return p == std::string::npos ? line : line.substr(p + 2);
    }
  }
  return "unknown";
}

// n small unconnected triangles spread through a cube: a large scene for build timings.
std::vector<std::array<Vec3, 3>> small_triangles(size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<Vec3, 3>> out(n);
  for (auto& t : out) {
    const Vec3 c(u(rng), u(rng), u(rng));
    for (auto& v : t) v = c + 0.01 * Vec3(u(rng), u(rng), u(rng));
  }
  return out;
}

}  // namespace

int run_throughput(const Options& opt) {
  const int width = 800, height = 600;
  const int repeats = opt.quick ? 1 : 3;
  std::cout << "throughput: nearest-hit queries, one thread, " << width << "x" << height
            << ", BVH boxes tested with " << bvh_isa_name(pick_bvh_isa()) << "\n";

  // The bunny, and what its scene takes before any accelerator is built.
  const size_t rss_empty = current_rss_bytes();
  Scene bunny = bunny_scene(width, height);
  const size_t n = bunny.triangles.size();
  const size_t rss_scene = current_rss_bytes();
  double t_bvh = 0;
  auto bvh = build_timed(AccelKind::bvh, bunny, true, &t_bvh);
  const size_t rss_bvh = current_rss_bytes();
  const size_t peak_after_bvh = peak_rss_bytes();
  const auto& bstats = static_cast<const Bvh&>(*bvh).stats();

  double t_spheres = 0, t_spheres_orig = 0, t_embree = 0;
  auto spheres = build_timed(AccelKind::spheres, bunny, true, &t_spheres);
  auto spheres_orig = build_timed(AccelKind::spheres, bunny, false, &t_spheres_orig);
  std::unique_ptr<Accelerator> embree;
  if (have_embree()) embree = build_timed(AccelKind::embree, bunny, true, &t_embree);
  BruteForce brute(bunny, TriangleTest::frame);

  const auto primary = primary_queries(bunny.camera);
  const auto incoherent = incoherent_queries(bunny, *bvh, primary, primary.size(), 7);

  // Brute force tests all 69k triangles per ray: on the bunny it gets a sample of the rays
  // (every 97th), enough for its rate; it also gets the whole image on a small mesh below.
  std::vector<Entry> entries;
  if (embree) entries.push_back({"embree", embree.get(), 1});
  entries.push_back({"bvh", bvh.get(), 1});
  entries.push_back({"spheres", spheres.get(), 1});
  entries.push_back({"spheres_original", spheres_orig.get(), 1});
  entries.push_back({"brute", &brute, size_t(opt.quick ? 997 : 97)});

  Csv csv(opt.out + "/throughput.csv",
          {"mesh", "triangles", "accel", "rays", "queries", "hits", "seconds", "mrays_per_s",
           "ratio_vs_embree", "nodes_per_ray", "triangles_per_ray"});
  std::map<std::string, std::map<std::string, double>> mrays;  // [rays][accel]
  // Rounds: every accelerator once per round, the best of the rounds kept, so that a burst of
  // other work on the machine falls on all of them alike (brute force runs once).
  auto record = [&](const std::string& mesh, size_t tris, const std::string& kind,
                    const std::vector<RayQuery>& queries, std::vector<Entry>& list,
                    std::map<std::string, double>& out) {
    std::vector<BatchResult> best(list.size());
    for (auto& b : best) b.seconds = 1e300;
    for (int round = 0; round < std::max(repeats, 1) + (opt.quick ? 0 : 2); ++round) {
      for (size_t i = 0; i < list.size(); ++i) {
        if (list[i].stride > 1 && round > 0) continue;
        const BatchResult b = run_nearest(*list[i].accel, queries, list[i].stride);
        if (b.seconds < best[i].seconds) best[i] = b;
      }
    }
    for (size_t i = 0; i < list.size(); ++i) {
      const Entry& e = list[i];
      const BatchResult& b = best[i];
      const size_t count = (queries.size() + e.stride - 1) / e.stride;
      const double rate = count / b.seconds / 1e6;
      out[e.name] = rate;
      const double ratio = out.count("embree") ? rate / out["embree"] : 0.0;
      csv.row({mesh, std::to_string(tris), e.name, kind, std::to_string(count),
               std::to_string(b.hits), fmt(b.seconds), fmt(rate), fmt(ratio),
               fmt(double(b.counts.nodes) / count), fmt(double(b.counts.triangles) / count)});
      std::printf("  %-11s %-10s %-17s %8.3f Mrays/s  (%zu rays%s, %.2f s)%s\n", mesh.c_str(),
                  kind.c_str(), e.name.c_str(), rate, count, e.stride > 1 ? ", sampled" : "",
                  b.seconds, ratio > 0 ? ("  " + fmt(ratio, 3) + "x embree").c_str() : "");
    }
  };
  record("bunny", n, "primary", primary, entries, mrays["primary"]);
  record("bunny", n, "incoherent", incoherent, entries, mrays["incoherent"]);

  // A small mesh where brute force can do every ray of the image: the bunny simplified.
  Scene small = small_bunny_scene(width, height, 2500);
  auto s_bvh = build_timed(AccelKind::bvh, small, true, nullptr);
  auto s_spheres = build_timed(AccelKind::spheres, small, true, nullptr);
  auto s_spheres_orig = build_timed(AccelKind::spheres, small, false, nullptr);
  std::unique_ptr<Accelerator> s_embree;
  if (have_embree()) s_embree = build_timed(AccelKind::embree, small, true, nullptr);
  BruteForce s_brute(small, TriangleTest::frame);
  std::vector<Entry> small_entries;
  if (s_embree) small_entries.push_back({"embree", s_embree.get(), 1});
  small_entries.push_back({"bvh", s_bvh.get(), 1});
  small_entries.push_back({"spheres", s_spheres.get(), 1});
  small_entries.push_back({"spheres_original", s_spheres_orig.get(), 1});
  small_entries.push_back({"brute", &s_brute, size_t(opt.quick ? 16 : 2)});
  const auto s_primary = primary_queries(small.camera);
  const auto s_incoherent = incoherent_queries(small, *s_bvh, s_primary, s_primary.size(), 7);
  std::map<std::string, std::map<std::string, double>> small_mrays;
  record("small_bunny", small.triangles.size(), "primary", s_primary, small_entries,
         small_mrays["primary"]);
  record("small_bunny", small.triangles.size(), "incoherent", s_incoherent, small_entries,
         small_mrays["incoherent"]);

  // BVH build speed on a scene of a million triangles, and Embree's for comparison.
  const size_t big_n = opt.quick ? 200000 : 1000000;
  double big_bvh_s = 0, big_embree_s = 0;
  {
    Scene big =
        triangle_soup_scene(small_triangles(big_n, 3), Vec3(0, 0, 4), Vec3(0), width, height);
    big_bvh_s = best_of(opt.quick ? 1 : 2, [&] { Bvh b(big); });
    if (have_embree()) build_timed(AccelKind::embree, big, true, &big_embree_s);
  }

  // The full tracer (stage shadows: primary rays and shadow feelers) with no observer, on
  // the bunny: what the accelerator's rate becomes inside a render.
  RenderOptions ro;
  ro.stage = Stage::shadows;
  ro.threads = 1;
  const TextureSampler textures(bunny, ro.texture_filter);
  auto render_rate = [&](const Accelerator& a) {
    RenderStats best;
    best.seconds = 1e300;
    for (int r = 0; r < repeats; ++r) {
      RenderStats st;
      render_image(bunny, a, ro, textures, &st);
      if (st.seconds < best.seconds) best = st;
    }
    return best;
  };
  const RenderStats r_bvh = render_rate(*bvh);
  RenderStats r_embree;
  if (embree) r_embree = render_rate(*embree);
  const double r_bvh_rate = r_bvh.counts.total() / r_bvh.seconds / 1e6;
  const double r_embree_rate = embree ? r_embree.counts.total() / r_embree.seconds / 1e6 : 0.0;
  std::printf(
      "  render (stage shadows, no observer, 1 thread): bvh %.3f Mrays/s (%.2f s), embree %.3f "
      "Mrays/s (%.2f s)\n",
      r_bvh_rate, r_bvh.seconds, r_embree_rate, r_embree.seconds);

  const double scene_b = double(scene_bytes(bunny)) / n;
  const double bvh_b = double(bstats.bytes) / n;
  const double bunny_build_rate = n / std::max(1e-9, bstats.build_seconds);
  const double big_build_rate = big_n / std::max(1e-9, big_bvh_s);
  std::printf(
      "  bvh build: bunny %.1f ms (%.2f M tris/s), %zu tris %.0f ms (%.2f M tris/s); embree %.0f "
      "ms\n",
      bstats.build_seconds * 1e3, bunny_build_rate / 1e6, big_n, big_bvh_s * 1e3,
      big_build_rate / 1e6, big_embree_s * 1e3);
  std::printf(
      "  memory: scene %.1f + bvh %.1f = %.1f bytes/triangle; rss +%.1f MB for the bvh; peak rss "
      "%.1f MB\n",
      scene_b, bvh_b, scene_b + bvh_b, (double(rss_bvh) - double(rss_scene)) / 1e6,
      peak_after_bvh / 1e6);

  // The summary object.
  Json j;
  j["machine"] = cpu_model();
  j["load_average"] = load_average();
  j["image"] = std::to_string(width) + "x" + std::to_string(height);
  j["threads"] = 1;
  j["bunny_triangles"] = n;
  j["brute_bunny_ray_sample"] =
      "every " + std::to_string(entries.back().stride) + "th primary/incoherent ray";
  for (const char* kind : {"primary", "incoherent"}) {
    Json m, ratio;
    for (const auto& [name, rate] : mrays[kind]) {
      m[name] = rate;
      if (mrays[kind].count("embree")) ratio[name] = rate / mrays[kind]["embree"];
    }
    j[std::string(kind) + "_mrays"] = m;
    j[std::string(kind) + "_vs_embree"] = ratio;
  }
  j["spheres_vs_brute_bunny_primary"] = mrays["primary"]["spheres"] / mrays["primary"]["brute"];
  j["spheres_original_vs_brute_bunny_primary"] =
      mrays["primary"]["spheres_original"] / mrays["primary"]["brute"];
  j["spheres_vs_brute_bunny_incoherent"] =
      mrays["incoherent"]["spheres"] / mrays["incoherent"]["brute"];
  {
    Json s;
    s["mesh"] = "the bunny simplified by vertex clustering";
    s["triangles"] = small.triangles.size();
    for (const char* kind : {"primary", "incoherent"}) {
      Json m;
      for (const auto& [name, rate] : small_mrays[kind]) m[name] = rate;
      s[std::string(kind) + "_mrays"] = m;
    }
    s["spheres_vs_brute_primary"] =
        small_mrays["primary"]["spheres"] / small_mrays["primary"]["brute"];
    s["bvh_vs_brute_primary"] = small_mrays["primary"]["bvh"] / small_mrays["primary"]["brute"];
    j["small_mesh"] = s;
  }
  j["build_seconds"] = {
      {"bvh", bstats.build_seconds}, {"spheres", t_spheres}, {"embree", t_embree}};
  j["bvh"] = {{"nodes", bstats.nodes},
              {"leaves", bstats.leaves},
              {"depth", bstats.depth},
              {"isa", bvh_isa_name(static_cast<const Bvh&>(*bvh).isa())}};
  j["bvh_build_tris_per_s_bunny"] = bunny_build_rate;
  j["bvh_build_large_triangles"] = big_n;
  j["bvh_build_tris_per_s_large"] = big_build_rate;
  j["embree_build_tris_per_s_large"] = big_embree_s > 0 ? big_n / big_embree_s : 0.0;
  j["scene_bytes_per_triangle"] = scene_b;
  j["bvh_bytes_per_triangle"] = bvh_b;
  j["scene_plus_bvh_bytes_per_triangle"] = scene_b + bvh_b;
  j["rss_for_bvh_mb"] = (double(rss_bvh) - double(rss_scene)) / 1e6;
  j["rss_for_scene_mb"] = (double(rss_scene) - double(rss_empty)) / 1e6;
  j["peak_rss_after_bvh_mb"] = peak_after_bvh / 1e6;
  j["peak_rss_mb"] = peak_rss_bytes() / 1e6;
  j["render_no_observer"] = {{"scene", "bunny, stage shadows, 1 light, 800x600"},
                             {"bvh_seconds", r_bvh.seconds},
                             {"bvh_mrays", r_bvh_rate},
                             {"embree_seconds", r_embree.seconds},
                             {"embree_mrays", r_embree_rate},
                             {"rays", r_bvh.counts.total()}};
  auto target = [](double measured, double goal, bool at_least = true) {
    return Json{{"measured", measured},
                {"target", goal},
                {"met", at_least ? measured >= goal : measured <= goal}};
  };
  Json targets;
  if (mrays["primary"].count("embree")) {
    targets["bvh_vs_embree_primary"] =
        target(mrays["primary"]["bvh"] / mrays["primary"]["embree"], 1.0);
    targets["bvh_vs_embree_incoherent"] =
        target(mrays["incoherent"]["bvh"] / mrays["incoherent"]["embree"], 0.7);
  }
  targets["spheres_vs_brute_bunny"] =
      target(mrays["primary"]["spheres"] / mrays["primary"]["brute"], 50.0);
  targets["bvh_build_tris_per_s"] = target(big_build_rate, 1e6);
  targets["scene_plus_bvh_bytes_per_triangle"] = target(scene_b + bvh_b, 200.0, false);
  j["targets"] = targets;
  update_summary(opt.out, "throughput", j);
  std::cout << "  wrote " << csv.path() << " and " << opt.out << "/summary.json (throughput)\n";
  return 0;
}

}  // namespace raystep::bench

namespace raystep::bench {

// raystep-bench probe ACCEL[,ACCEL...] primary|incoherent SECONDS: runs the accelerators'
// queries on the bunny in turn, round after round, for a while (for a profiler such as
// `perf record`, or to compare two on a busy machine); prints each one's best rate and its
// ratio to the first.
int run_probe(const std::string& accels, const std::string& kind, double seconds) {
  if (accels == "build") {  // raystep-bench probe build N THREADS: BVH builds of N small triangles
    const size_t n = std::stoul(kind);
    Scene big = triangle_soup_scene(small_triangles(n, 3), Vec3(0, 0, 4), Vec3(0), 800, 600);
    for (int i = 0; i < 3; ++i) {
      Bvh b(big, int(seconds));
      std::printf(
          "bvh build of %zu triangles, %d threads: %.1f ms (%.2f M/s), %zu nodes, sah %.1f\n", n,
          b.stats().build_threads, b.stats().build_seconds * 1e3, n / b.stats().build_seconds / 1e6,
          b.stats().nodes, b.stats().sah_cost);
    }
    return 0;
  }
  Scene bunny = bunny_scene(800, 600);
  std::vector<std::string> names;
  for (size_t p = 0; p <= accels.size();) {
    const size_t q = std::min(accels.find(',', p), accels.size());
    names.push_back(accels.substr(p, q - p));
    p = q + 1;
  }
  std::vector<std::unique_ptr<Accelerator>> list;
  for (const auto& accel : names) {
    AccelKind k = accel == "embree"                ? AccelKind::embree
                  : accel.rfind("spheres", 0) == 0 ? AccelKind::spheres
                  : accel == "brute"               ? AccelKind::brute
                                                   : AccelKind::bvh;
    list.push_back(build_timed(k, bunny, accel != "spheres_original", nullptr));
  }
  auto helper = build_timed(AccelKind::bvh, bunny, true, nullptr);
  const auto primary = primary_queries(bunny.camera);
  auto queries = kind != "incoherent"
                     ? primary
                     : incoherent_queries(bunny, *helper, primary, primary.size(), 7);
  if (kind == "away") {  // rays that miss everything: the fixed cost of a query
    for (auto& q : queries) q = make_query(q.ray.origin, -q.ray.direction, q.t_max);
  }
  std::vector<double> best(list.size(), 0.0);
  const double start = now();
  while (now() - start < seconds) {
    for (size_t i = 0; i < list.size(); ++i) {
      const BatchResult b = run_nearest(*list[i], queries);
      best[i] = std::max(best[i], queries.size() / b.seconds / 1e6);
    }
  }
  for (size_t i = 0; i < list.size(); ++i) {
    std::printf("%s %s: %.3f Mrays/s (%.3fx %s)\n", names[i].c_str(), kind.c_str(), best[i],
                best[i] / best[0], names[0].c_str());
  }
  return 0;
}

}  // namespace raystep::bench
