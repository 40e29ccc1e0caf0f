// raystep-bench compare: raystep, POV-Ray and Tachyon side by side on the same scenes
// (bench/README.md, "compare"). Each scene is exported with the very triangles, camera and
// lights raystep traces (raystep-pov-export, raystep-tachyon-export); each program then runs
// as a whole process on one thread, at 800x600 without anti-aliasing, the three in turn in
// every round so that a burst of other work on the machine falls on all of them alike. Each
// run gives its wall time, CPU time and peak memory as a process, and its tracing time alone
// as the program itself reports it. The fastest round counts.
//
// The scenes: the showcase (scenes/showcase.json), and the Stanford bunny of glmark2 on a
// mirror floor under one light, at 70 k triangles and subdivided to 279 k, 1.1 M and 3.3 M
// (bench/subdivided_bunny.hpp), written as binary PLY under the results folder.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>

#include "bench_common.hpp"
#include "bench_programs.hpp"
#include "child_process.hpp"
#include "core/image.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"
#include "subdivided_bunny.hpp"

namespace raystep::bench {

namespace {

namespace fs = std::filesystem;

// One program's way of rendering an exported scene, and of telling how long it traced.
struct Program {
  std::string name;  // raystep, povray, tachyon
};

const std::vector<Program> kPrograms = {{"raystep"}, {"povray"}, {"tachyon"}};

struct CompareScene {
  std::string name;  // showcase, bunny-70k, ...
  std::string json;  // the raystep scene file (absolute)
  size_t triangles = 0;
};

// A number from a program's own report, e.g. "Trace Time: ... (1.549 seconds)".
double reported_seconds(const std::string& output, const std::string& pattern) {
  std::smatch m;
  if (std::regex_search(output, m, std::regex(pattern))) return std::stod(m[1]);
  return NAN;
}

struct Run {
  ChildRun process;
  double trace_s = NAN;  // the program's own figure for tracing alone
  double parse_s = NAN;  // reading the scene, where the program reports it
};

// Runs program p on the scene `stem` of the folder (raystep reads `json`, the others the
// exported stem.pov or stem.dat beside it); its picture is stem-PROGRAM.png.
Run run_program(const Options& opt, const Program& p, const std::string& folder,
                const std::string& stem, const std::string& json) {
  const std::string log = folder + "/" + stem + "-" + p.name + ".log";
  const std::string image = stem + "-" + p.name + ".png";
  Run r;
  if (p.name == "raystep") {
    r.process =
        run_child({opt.raystep, "render", json, "-o", image, "--threads", "1"}, folder, log);
    r.trace_s = reported_seconds(r.process.output, R"(rendered \d+x\d+ in ([0-9.]+) s)");
  } else if (p.name == "povray") {
    r.process = run_child({"povray", "-D", "+Q8", "-A", "+WT1", "+W800", "+H600",
                           "+I" + stem + ".pov", "+O" + image, "+FN8", "File_Gamma=1.0"},
                          folder, log);
    r.trace_s = reported_seconds(r.process.output, R"(Trace Time:[^(]*\(([0-9.]+) seconds\))");
    r.parse_s = reported_seconds(r.process.output, R"(Parse Time:[^(]*\(([0-9.]+) seconds\))");
  } else {
    r.process = run_child({"tachyon", stem + ".dat", "-numthreads", "1", "-aasamples", "0",
                           "-shade_phong", "-format", "PNG", "-o", image},
                          folder, log);
    r.trace_s = reported_seconds(r.process.output, R"(Ray Tracing Time:\s*([0-9.]+) seconds)");
    r.parse_s = reported_seconds(r.process.output, R"(Scene Parsing Time:\s*([0-9.]+) seconds)");
  }
  if (r.process.exit_code != 0)
    throw std::runtime_error(p.name + " failed on " + stem + " (exit " +
                             std::to_string(r.process.exit_code) + "), see " + log + ":\n" +
                             r.process.output.substr(0, 2000));
  return r;
}

// The three pictures of one scene in a row (raystep, POV-Ray, Tachyon) at half size, each 2x2
// block averaged, for the reader to see that the scenes match.
void write_side_by_side(const std::string& folder, const std::string& stem) {
  // Each picture as the light it stands for: raystep's PNG says sRGB, POV-Ray's (File_Gamma
  // 1.0) says linear, and Tachyon writes the light itself with no tag at all, so its codes are
  // read as they are. The row is written with the sRGB curve, as raystep writes.
  std::vector<Image> images;
  for (const Program& p : kPrograms) {
    const std::string path = folder + "/" + stem + "-" + p.name + ".png";
    images.push_back(p.name == "tachyon" ? read_image_codes(path) : read_image(path));
  }
  const int w = images[0].width() / 2, h = images[0].height() / 2, gap = 6;
  Image row(3 * w + 2 * gap, h, Color(1.0));
  for (int k = 0; k < 3; ++k) {
    const Image& im = images[k];
    for (int y = 0; y < std::min(h, im.height() / 2); ++y)
      for (int x = 0; x < std::min(w, im.width() / 2); ++x)
        row.set(k * (w + gap) + x, y,
                0.25 * (im.at(2 * x, 2 * y) + im.at(2 * x + 1, 2 * y) + im.at(2 * x, 2 * y + 1) +
                        im.at(2 * x + 1, 2 * y + 1)));
  }
  write_image(folder + "/" + stem + "-side-by-side.png", row);
}

struct Best {
  double wall = INFINITY, cpu = INFINITY, trace = INFINITY, parse = INFINITY, rss = 0;
  void add(const Run& r) {
    wall = std::min(wall, r.process.wall_s);
    cpu = std::min(cpu, r.process.cpu_s);
    if (std::isfinite(r.trace_s)) trace = std::min(trace, r.trace_s);
    if (std::isfinite(r.parse_s)) parse = std::min(parse, r.parse_s);
    rss = std::max(rss, r.process.max_rss_mb);
  }
};

}  // namespace

int run_compare(const Options& opt) {
  for (const char* program : {"povray", "tachyon"}) {
    if (!on_path(program))
      throw std::runtime_error(std::string(program) +
                               " is not installed (scripts/install-deps.sh installs it)");
  }
  const std::string out = fs::absolute(opt.out).string();
  const std::string folder = out + "/compare";
  fs::create_directories(folder);
  const fs::path self = fs::path(opt.exporter).parent_path();
  const std::string pov_export = opt.exporter;
  const std::string tachyon_export = (self / "raystep-tachyon-export").string();

  // The scenes, written once into the results folder.
  std::vector<CompareScene> scenes;
  {
    const std::string showcase = source_dir() + "/scenes/showcase.json";
    const Scene s = build_scene(load_scene_description(showcase));
    scenes.push_back({"showcase", showcase, s.triangles.size()});
  }
  const std::vector<BunnyLevel> levels =
      opt.quick ? std::vector<BunnyLevel>{BunnyLevel::original, BunnyLevel::quarter_million}
                : std::vector<BunnyLevel>{BunnyLevel::original, BunnyLevel::quarter_million,
                                          BunnyLevel::million, BunnyLevel::three_million};
  for (BunnyLevel level : levels) {
    const BunnyFiles f = write_bunny_on_mirror(folder, level);
    scenes.push_back({f.name, f.scene_json, f.triangles});
  }

  std::cout << "compare: raystep, POV-Ray 3.7 (+Q8) and Tachyon, one thread, 800x600, no AA\n";
  for (const CompareScene& s : scenes) {
    for (const auto& [exporter, ext] :
         {std::pair{pov_export, ".pov"}, std::pair{tachyon_export, ".dat"}}) {
      const ChildRun e = run_child({exporter, s.json, folder + "/" + s.name + ext}, folder,
                                   folder + "/" + s.name + "-export.log");
      if (e.exit_code != 0)
        throw std::runtime_error(exporter + " failed on " + s.json + ":\n" + e.output);
    }
  }

  Csv csv(out + "/compare.csv", {"scene", "triangles", "program", "round", "wall_s", "cpu_s",
                                 "trace_s", "parse_s", "max_rss_mb"});
  std::map<std::string, std::map<std::string, Best>> best;  // scene -> program -> best
  const int rounds = opt.quick ? 1 : 3;
  for (const CompareScene& s : scenes) {
    // The largest scenes take tens of seconds a run: two rounds are enough there.
    const int n = s.triangles > 2'000'000 ? std::min(rounds, 2) : rounds;
    for (int round = 0; round < n; ++round) {
      for (const Program& p : kPrograms) {
        const Run r = run_program(opt, p, folder, s.name, s.json);
        best[s.name][p.name].add(r);
        csv.row({s.name, std::to_string(s.triangles), p.name, std::to_string(round),
                 fmt(r.process.wall_s), fmt(r.process.cpu_s), fmt(r.trace_s), fmt(r.parse_s),
                 fmt(r.process.max_rss_mb)});
      }
    }
    write_side_by_side(folder, s.name);
    const Best &a = best[s.name]["raystep"], &b = best[s.name]["povray"],
               &c = best[s.name]["tachyon"];
    std::printf(
        "  %-16s %9zu triangles | trace %.3f / %.3f / %.3f s | whole %.2f / %.2f / %.2f s | "
        "cpu %.2f / %.2f / %.2f s | peak %.0f / %.0f / %.0f MB\n",
        s.name.c_str(), s.triangles, a.trace, b.trace, c.trace, a.wall, b.wall, c.wall, a.cpu,
        b.cpu, c.cpu, a.rss, b.rss, c.rss);
  }

  // The table docs/experiments.md shows, as Markdown, and the figures for summary.json.
  std::ofstream md(out + "/compare.md");
  md << "| scene | triangles | | raystep | POV-Ray 3.7 `+Q8` | Tachyon 0.99 | ahead of both |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n";
  Json j;
  j["load_average"] = load_average();
  j["settings"] = "one thread, 800x600, no anti-aliasing, depth 5, shadows; best of the rounds";
  bool ahead_everywhere = true;
  for (const CompareScene& s : scenes) {
    const Best &a = best[s.name]["raystep"], &b = best[s.name]["povray"],
               &c = best[s.name]["tachyon"];
    auto line = [&](const char* what, double x, double y, double z, const char* unit) {
      const bool ahead = x < y && x < z;
      ahead_everywhere = ahead_everywhere && ahead;
      char buf[256];
      std::snprintf(buf, sizeof buf, "| %s | %zu | %s | %.3g %s | %.3g %s | %.3g %s | %s |\n",
                    s.name.c_str(), s.triangles, what, x, unit, y, unit, z, unit,
                    ahead ? "yes" : "**no**");
      md << buf;
    };
    line("trace only", a.trace, b.trace, c.trace, "s");
    line("whole process, wall", a.wall, b.wall, c.wall, "s");
    line("whole process, CPU", a.cpu, b.cpu, c.cpu, "s");
    line("peak memory", a.rss, b.rss, c.rss, "MB");
    Json row;
    row["triangles"] = s.triangles;
    for (const Program& p : kPrograms) {
      const Best& x = best[s.name][p.name];
      row[p.name] = {{"trace_s", x.trace},
                     {"wall_s", x.wall},
                     {"cpu_s", x.cpu},
                     {"parse_s", std::isfinite(x.parse) ? Json(x.parse) : Json(nullptr)},
                     {"peak_rss_mb", x.rss}};
    }
    j["scenes"][s.name] = row;
  }
  j["raystep_ahead_in_every_row"] = ahead_everywhere;
  // The best figures of the bunny scenes, one row per program and size, for the plot
  // (bench/compare.gp).
  {
    Csv plot(out + "/compare_best.csv",
             {"program", "triangles", "trace_s", "wall_s", "cpu_s", "peak_rss_mb"});
    for (const Program& p : kPrograms) {
      for (const CompareScene& s : scenes) {
        if (s.name == "showcase") continue;
        const Best& x = best[s.name][p.name];
        plot.row({p.name, std::to_string(s.triangles), fmt(x.trace), fmt(x.wall), fmt(x.cpu),
                  fmt(x.rss)});
      }
    }
  }
  update_summary(out, "compare", j);
  std::cout << "  raystep ahead of both in every row: " << (ahead_everywhere ? "yes" : "no")
            << "\n  wrote " << csv.path() << ", " << out << "/compare.md, the pictures in "
            << folder << " (*-side-by-side.png) and " << out << "/summary.json (compare)\n";
  return 0;
}

}  // namespace raystep::bench
