// raystep-bench live: how soon the live mode (docs/live.md) shows a change. On the showcase at
// 800x600, two threads, a sequence of key-like changes -- a camera turn, an object move (the
// bunny, the scene's one imported mesh, turned about OY), a light's intensity, a stage switch --
// each timed from the change to the first coarse pass (LiveScene::prepare and the pass of block
// 8 of render_progressive) and to the final image. The target: the first coarse image within
// 100 ms of the key (bench/README.md, "live"), so that a held key feels like moving the scene.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>

#include "bench_common.hpp"
#include "bench_programs.hpp"
#include "live/live_scene.hpp"
#include "live/live_steps.hpp"
#include "render/progressive.hpp"
#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"

namespace raystep::bench {

namespace {

constexpr double kFirstImageTarget = 0.100;  // seconds from the key to the first coarse image

struct Timing {
  double prepare = 0, first = 0, final = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The change's own time (it edits the description), then prepare, then the passes.
Timing measure(LiveScene& live, const std::function<void()>& change) {
  Timing t;
  const double start = now();
  change();
  live.prepare();
  t.prepare = now() - start;
  std::atomic<bool> cancel{false};
  render_progressive(live.scene(), live.accelerator(), live.options(), live.textures(), cancel,
                     [&](const ProgressivePass& pass) {
                       const double at = now() - start;
                       if (pass.block == kProgressiveBlocks.front()) t.first = at;
                       if (pass.last) t.final = at;
                     });
  return t;
}

}  // namespace

int run_live(const Options& o) {
  SceneDescription d = load_scene_description(source_dir() + "/scenes/showcase.json");
  d.camera.width = 800;
  d.camera.height = 600;
  RenderOptions options;
  options.threads = 2;
  const double load_at_start = load_average();
  const int rounds = o.quick ? 2 : 7;
  std::cout << "live: the showcase at 800x600, 2 threads; from a change to the first coarse pass "
               "(block 8) and to the final image, "
            << rounds << " rounds (load " << fmt(load_at_start, 2) << ")\n";
  const double open_start = now();
  LiveScene live(d, options);
  live.prepare();
  const double open = now() - open_start;
  std::cout << "  opening (load, build, BVH): " << fmt(open, 3) << " s\n";
  const LiveSteps steps = LiveSteps::for_scene(live.scene());
  // Where an object move's time goes: the scene's build (the bunny's import among it) and the
  // accelerator's, each alone, the best of three.
  const double build_s = best_of(3, [&] { build_scene(d); });
  SceneDescription no_files = d;
  std::erase_if(no_files.objects, [](const ObjectDescription& od) {
    return std::holds_alternative<MeshFile>(od.geometry);
  });
  const double import_s = build_s - best_of(3, [&] { build_scene(no_files); });
  const Scene built = build_scene(d);
  const double accel_s = best_of(3, [&] { make_accelerator(built, options); });
  std::cout << "  an object move's parts: build_scene " << fmt(1e3 * build_s, 3) << " ms (the mesh "
            << "files' import " << fmt(1e3 * import_s, 3) << " ms of it), "
            << make_accelerator(built, options)->name() << " build " << fmt(1e3 * accel_s, 3)
            << " ms\n";

  int sign = 1;  // the changes alternate direction, so the scene stays in view
  SceneMoves bunny_turn = step_moves(LiveMove::rotate_y, +1, steps);
  bunny_turn.objects = {"bunny"};
  const std::vector<std::pair<std::string, std::function<void()>>> changes = {
      {"camera_turn", [&] { live.move(step_moves(LiveMove::turn_right, sign, steps)); }},
      {"object_move",
       [&] {
         SceneMoves m = bunny_turn;
         m.rotate_y *= sign;
         live.move(m);
       }},
      {"light_intensity",
       [&] {
         live.description().lights[0].light.intensity *= sign > 0 ? 0.9 : 1 / 0.9;
         live.changed(LiveScene::Change::lights);
       }},
      {"stage_switch",
       [&] {
         live.options().stage =
             live.options().stage == Stage::shadows ? Stage::shading : Stage::shadows;
         live.changed(LiveScene::Change::options);
       }},
  };
  Csv csv(o.out + "/live.csv", {"change,round,prepare_s,first_coarse_s,final_s"});
  std::map<std::string, std::vector<Timing>> by_change;
  for (int r = 0; r < rounds; ++r) {
    for (const auto& [name, change] : changes) {
      const Timing t = measure(live, change);
      by_change[name].push_back(t);
      csv.row({name, std::to_string(r), fmt(t.prepare, 5), fmt(t.first, 5), fmt(t.final, 5)});
    }
    sign = -sign;
  }
  Json summary = Json::object();
  summary["scene"] = "scenes/showcase.json";
  summary["size"] = "800x600";
  summary["threads"] = 2;
  summary["rounds"] = rounds;
  summary["open_s"] = open;
  summary["object_move_parts"] = {
      {"build_scene_s", build_s}, {"mesh_import_s", import_s}, {"accelerator_s", accel_s}};
  summary["load_average"] = load_at_start;
  bool met = true;
  std::printf("  %-16s %12s %12s %12s %12s %12s\n", "change", "prepare med", "first med",
              "first max", "final med", "final max");
  for (const auto& [name, change] : changes) {
    std::vector<double> prepare, first, final;
    for (const Timing& t : by_change[name]) {
      prepare.push_back(t.prepare);
      first.push_back(t.first);
      final.push_back(t.final);
    }
    const double first_max = *std::max_element(first.begin(), first.end());
    const double final_max = *std::max_element(final.begin(), final.end());
    std::printf("  %-16s %10.1f ms %10.1f ms %10.1f ms %10.1f ms %10.1f ms\n", name.c_str(),
                1e3 * median(prepare), 1e3 * median(first), 1e3 * first_max, 1e3 * median(final),
                1e3 * final_max);
    Json j;
    j["prepare_median_s"] = median(prepare);
    j["first_coarse_median_s"] = median(first);
    j["first_coarse_max_s"] = first_max;
    j["final_median_s"] = median(final);
    j["final_max_s"] = final_max;
    summary["changes"][name] = j;
    const bool this_met = median(first) <= kFirstImageTarget;
    summary["targets"]["first_coarse_" + name] = {
        {"measured", median(first)}, {"target", kFirstImageTarget}, {"met", this_met}};
    met = met && this_met;
  }
  const LiveScene::Builds& b = live.builds();
  summary["builds"] = {{"scenes", b.scenes},
                       {"accelerators", b.accelerators},
                       {"samplers", b.samplers},
                       {"imported_meshes", b.imported_meshes}};
  summary["quick"] = o.quick;
  summary["load_average_at_end"] = load_average();
  update_summary(o.out, "live", summary);
  std::cout << "  first coarse image within " << 1e3 * kFirstImageTarget << " ms (median of each "
            << "change): " << (met ? "met" : "missed (see the misses above)")
            << "; builds: " << b.scenes << " scenes, " << b.accelerators << " accelerators, "
            << b.samplers << " samplers\n";
  std::cout << "  " << csv.path() << "\n";
  return 0;
}

}  // namespace raystep::bench
