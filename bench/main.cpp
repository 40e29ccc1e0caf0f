// raystep-bench: the speed benchmarks (bench/README.md). bench/run.sh is the usual way in.
//   raystep-bench throughput  [--out DIR] [--quick]
//   raystep-bench render      [--out DIR] [--quick] [--raystep PATH] [--exporter PATH]
//   raystep-bench compare     [--out DIR] [--quick]   raystep, POV-Ray and Tachyon side by side
//   raystep-bench experiments [--out DIR] [--quick] [--only 1|2|3]
//   raystep-bench plug-ins    [--out DIR] [--quick]   what the student build's plug-in points cost
//   raystep-bench live        [--out DIR] [--quick]   how soon the live mode shows a change
//   raystep raystep-bench tree SCENE.json   the sphere tree of a scene, level by level (lesson 7)
//   raystep-bench probe ACCELS primary|incoherent|away SECONDS   (for profilers)
//   raystep-bench probe build TRIANGLES THREADS                  (BVH build timings)
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>

#include "bench_common.hpp"
#include "bench_programs.hpp"

int main(int argc, char** argv) {
  using namespace raystep::bench;
  if (argc < 2) {
    std::cerr << "usage: raystep-bench throughput|render|experiments|live [--out DIR] [--quick] "
                 "[--raystep PATH]"
                 " [--exporter PATH] [--only N]\n       raystep-bench tree SCENE.json\n";
    return 2;
  }
  const std::string command = argv[1];
  if (command == "tree" && argc == 3) {
    try {
      return run_tree(argv[2]);
    } catch (const std::exception& e) {
      std::cerr << "raystep-bench tree: " << e.what() << "\n";
      return 1;
    }
  }
  if (command == "probe" && argc >= 4)
    return run_probe(argv[2], argv[3], argc >= 5 ? std::atof(argv[4]) : 5.0);
  Options o;
  o.out = source_dir() + "/bench/results";
  const std::filesystem::path self = std::filesystem::absolute(argv[0]).parent_path();
  o.raystep = (self / "raystep").string();
  o.exporter = (self / "raystep-pov-export").string();
  for (int i = 2; i < argc; ++i) {
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        std::cerr << name << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (!std::strcmp(argv[i], "--out"))
      o.out = value("--out");
    else if (!std::strcmp(argv[i], "--quick"))
      o.quick = true;
    else if (!std::strcmp(argv[i], "--raystep"))
      o.raystep = value("--raystep");
    else if (!std::strcmp(argv[i], "--exporter"))
      o.exporter = value("--exporter");
    else if (!std::strcmp(argv[i], "--only"))
      o.only = value("--only");
    else {
      std::cerr << "unknown option " << argv[i] << "\n";
      return 2;
    }
  }
  std::filesystem::create_directories(o.out);
  try {
    if (command == "throughput") return run_throughput(o);
    if (command == "render") return run_render(o);
    if (command == "compare") return run_compare(o);
    if (command == "experiments") return run_experiments(o);
    if (command == "plug-ins") return run_plug_in_overhead(o);
    if (command == "live") return run_live(o);
  } catch (const std::exception& e) {
    std::cerr << "raystep-bench " << command << ": " << e.what() << "\n";
    return 1;
  }
  std::cerr << "unknown benchmark '" << command
            << "' (throughput, render, compare, experiments, plug-ins, live)\n";
  return 2;
}
