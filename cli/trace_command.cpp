// raystep trace: why is this pixel this colour? Records the whole recursion of chosen pixels
// as a ray tree (docs/ray-tree-format.md).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "common_options.hpp"
#include "core/error.hpp"
#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "trace/ray_tree_json.hpp"

namespace raystep::cli {

namespace {

struct TraceArgs {
  CommonOptions common;
  std::vector<std::string> pixels;  // "X,Y"
  std::vector<int> region;          // X0, Y0, X1, Y1 (inclusive)
  std::string output;
  std::string command_line;
};

std::pair<int, int> parse_pixel(const std::string& text) {
  int x = 0, y = 0;
  char comma = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d %c %d %c", &x, &comma, &y, &extra) != 3 || comma != ',') {
    throw InputError("command line", "--pixel " + text, "X,Y (two whole numbers)", "\"" + text + "\"");
  }
  return {x, y};
}

void check_inside(const std::string& option, int x, int y, const Camera& c) {
  if (x < 0 || y < 0 || x >= c.width || y >= c.height) {
    throw InputError("command line", option,
                     "a pixel inside the " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                         " image (0 <= X < " + std::to_string(c.width) + ", 0 <= Y < " +
                         std::to_string(c.height) + ")",
                     std::to_string(x) + "," + std::to_string(y));
  }
}

int run_trace(const TraceArgs& a) {
  const RenderOptions options = to_render_options(a.common);
  SceneDescription description = load_and_move(a.common);
  std::vector<std::string> warnings;
  const Scene scene = build_scene(description, &warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";

  std::vector<std::pair<int, int>> pixels;
  for (const auto& p : a.pixels) {
    const auto [x, y] = parse_pixel(p);
    check_inside("--pixel " + p, x, y, scene.camera);
    pixels.emplace_back(x, y);
  }
  if (!a.region.empty()) {
    const int x0 = std::min(a.region[0], a.region[2]), x1 = std::max(a.region[0], a.region[2]);
    const int y0 = std::min(a.region[1], a.region[3]), y1 = std::max(a.region[1], a.region[3]);
    check_inside("--region (first corner)", x0, y0, scene.camera);
    check_inside("--region (second corner)", x1, y1, scene.camera);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) pixels.emplace_back(x, y);
  }
  if (pixels.empty()) throw InputError("command line", "--pixel/--region", "at least one pixel", "none");

  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  const Tracer tracer(scene, *accel, options, textures);
  TraceHeader header{a.common.scene_path, options, accel->name(), a.command_line};
  RayTreeWriter writer(a.output, scene, *accel, header);
  RayTreeRecorder recorder;
  RayCounts counts;
  for (const auto& [x, y] : pixels) {
    if (interrupted()) {
      std::cerr << "interrupted: no ray tree written\n";
      return kExitInterrupted;
    }
    // The same samples, in the same order, combined the same way as Tracer::pixel.
    const auto points = Tracer::sample_points(x, y, options.antialias);
    std::vector<RayTree> trees;
    std::array<Color, 4> colors;
    for (int i = 0; i < points.count; ++i) {
      colors[i] = tracer.sample(points.points[i].x, points.points[i].y, counts, &recorder);
      trees.push_back(recorder.take());
    }
    writer.write_pixel(x, y, Tracer::combine(colors.data(), points.count), trees);
  }
  const uint64_t bytes = writer.finish();
  std::cerr << "wrote " << a.output << ": " << pixels.size() << " pixel(s), " << writer.rays_written()
            << " rays, " << bytes << " bytes\n";
  std::cout << a.output << "\n";
  return 0;
}

}  // namespace

std::function<int()> add_trace_command(CLI::App& app, const std::string& command_line) {
  auto args = std::make_shared<TraceArgs>();
  args->command_line = command_line;
  CLI::App* cmd = app.add_subcommand("trace", "Record the ray tree of chosen pixels as JSON");
  add_common_options(*cmd, args->common);
  cmd->add_option("--pixel", args->pixels, "Pixel X,Y to trace (repeat for more)");
  cmd->add_option("--region", args->region, "Block of pixels X0,Y0,X1,Y1 (corners included)")
      ->expected(4)->delimiter(',');
  cmd->add_option("-o,--output", args->output, "Ray-tree JSON file")->required();
  return [args] { return run_trace(*args); };
}

}  // namespace raystep::cli
