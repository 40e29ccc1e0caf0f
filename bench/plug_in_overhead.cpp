// raystep-bench plug-ins: what the plug-in points (engine/plugins/plug_ins.hpp) cost raystep.
//
// raystep calls every idea of the course through a dispatcher that tests one pointer before
// running the engine's function. This benchmark renders each lesson's scene and the showcase on
// one thread, alternating two ways, in the same process:
//   none     nothing plugged in: what raystep runs;
//   engine   every slot filled with the engine's own function: the same work, plus one indirect
//            call per dispatch -- more than raystep's null test costs.
// The ratio engine/none is what a student build pays for calling every idea through a pointer;
// what raystep itself pays for the empty slots is measured against the revision before them by
// bench/plug_in_ab.sh. The images of both ways are compared too: they must be equal.
#include <iostream>

#include "bench_common.hpp"
#include "bench_programs.hpp"
#include "plugins/plug_ins.hpp"
#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"

namespace raystep::bench {

namespace {

struct Case {
  const char* name;
  const char* scene;
  Stage stage;
};

}  // namespace

int run_plug_in_overhead(const Options& o) {
  const Case cases[] = {
      {"lesson 1", "lessons/01-primary-rays/scene.json", Stage::primary},
      {"lesson 3", "lessons/03-reflection/scene.json", Stage::reflection},
      {"lesson 4", "lessons/04-refraction/scene.json", Stage::refraction},
      {"lesson 5", "lessons/05-shading/scene.json", Stage::shading},
      {"lesson 6", "lessons/06-shadows/scene.json", Stage::shadows},
      {"lesson 7", "lessons/07-hierarchies/scene.json", Stage::hierarchies},
      {"showcase", "scenes/showcase.json", Stage::shadows},
  };
  const int repeats = o.quick ? 1 : 5;
  const PlugIns engine = engine_plug_ins();
  std::cout << "plug-in points: seconds per render on 1 thread, best of " << repeats
            << " (alternating)\n";
  std::cout << "  scene       none      engine    engine/none  images\n";
  Json rows = Json::array();
  double worst = 0.0;
  for (const Case& c : cases) {
    const Scene scene = build_scene(load_scene_description(source_dir() + "/" + c.scene));
    RenderOptions options;
    options.stage = c.stage;
    options.threads = 1;
    const auto accel = make_accelerator(scene, options);
    const TextureSampler textures(scene, options.texture_filter);
    double best[2] = {1e30, 1e30};
    Image images[2];
    for (int r = 0; r < repeats; ++r) {
      for (int way = 0; way < 2; ++way) {
        install_plug_ins(way == 0 ? nullptr : &engine);
        const double t0 = now();
        images[way] = render_image(scene, *accel, options, textures);
        best[way] = std::min(best[way], now() - t0);
      }
    }
    install_plug_ins(nullptr);
    const bool equal = images[0].data() == images[1].data();
    const double ratio = best[1] / best[0];
    worst = std::max(worst, ratio);
    std::cout << "  " << c.name << std::string(12 - std::string(c.name).size(), ' ') << fmt(best[0])
              << "    " << fmt(best[1]) << "    " << fmt(ratio) << "       "
              << (equal ? "equal" : "DIFFERENT") << "\n";
    rows.push_back({{"scene", c.name},
                    {"none_s", best[0]},
                    {"engine_s", best[1]},
                    {"ratio", ratio},
                    {"equal", equal}});
    if (!equal) return 1;
  }
  update_summary(o.out, "plug_in_overhead",
                 {{"rows", rows}, {"worst_ratio", worst}, {"load", load_average()}});
  std::cout
      << "  worst engine/none: " << fmt(worst)
      << " (every idea called through a pointer; bench/plug_in_ab.sh measures raystep itself)\n";
  return 0;
}

}  // namespace raystep::bench
