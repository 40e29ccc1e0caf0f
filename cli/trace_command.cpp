// raystep trace: why is this pixel this colour? Records the whole recursion of chosen pixels
// as a ray tree (docs/ray-tree-format.md).
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <string_view>

#include "command_line_errors.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "core/error.hpp"
#include "core/whole_number.hpp"
#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "trace/pixel_trace.hpp"
#include "trace/ray_tree_json.hpp"
#include "trace/scene_reference.hpp"

namespace raystep::cli {

namespace {

struct TraceArgs {
  CommonOptions common;
  std::vector<std::string> pixels;  // "X,Y"
  std::vector<int> region;          // X0, Y0, X1, Y1 (inclusive)
  std::string output;
  std::string sphere_tree = name_in(kSphereTreeContentNames, SphereTreeContent::tested);
  std::string command_line;
  PixelTracing tracing;
};

std::pair<int64_t, int64_t> parse_pixel(const std::string& text) {
  const auto comma = text.find(',');
  const auto x = parse_whole_number(std::string_view(text).substr(0, comma));
  const auto y = comma == std::string::npos
                     ? std::nullopt
                     : parse_whole_number(std::string_view(text).substr(comma + 1));
  if (!x || !y) {
    throw InputError("command line", "--pixel " + text, "X,Y (two whole numbers)",
                     "\"" + text + "\"");
  }
  return {*x, *y};
}

void check_inside(const std::string& option, int64_t x, int64_t y, const CameraDescription& c) {
  if (x < 0 || y < 0 || x >= c.width || y >= c.height) {
    throw InputError("command line", option,
                     "a pixel inside the " + std::to_string(c.width) + "x" +
                         std::to_string(c.height) + " image (0 <= X < " + std::to_string(c.width) +
                         ", 0 <= Y < " + std::to_string(c.height) + ")",
                     std::to_string(x) + "," + std::to_string(y));
  }
}

// The pixels asked for, each inside the image, in the order given.
std::vector<std::pair<int, int>> chosen_pixels(const TraceArgs& a,
                                               const CameraDescription& camera) {
  std::vector<std::pair<int, int>> pixels;
  for (const auto& p : a.pixels) {
    const auto [x, y] = parse_pixel(p);
    check_inside("--pixel " + p, x, y, camera);
    pixels.emplace_back(static_cast<int>(x), static_cast<int>(y));
  }
  if (!a.region.empty()) {
    const int x0 = std::min(a.region[0], a.region[2]), x1 = std::max(a.region[0], a.region[2]);
    const int y0 = std::min(a.region[1], a.region[3]), y1 = std::max(a.region[1], a.region[3]);
    check_inside("--region (first corner)", x0, y0, camera);
    check_inside("--region (second corner)", x1, y1, camera);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) pixels.emplace_back(x, y);
  }
  if (pixels.empty())
    throw InputError("command line", "--pixel/--region", "at least one pixel", "none");
  return pixels;
}

int interrupted_exit() {
  std::cerr << "interrupted: no ray tree written\n";
  return kExitInterrupted;
}

int run_trace(const TraceArgs& a) {
  const RenderOptions options = to_render_options(a.common);
  for (const auto& p : a.pixels) parse_pixel(p);  // a typo fails before the scene is read
  SceneDescription description = load_and_move(a.common);
  // Every check before the scene is built (meshes imported) and anything traced.
  const std::vector<std::pair<int, int>> pixels = chosen_pixels(a, description.camera);
  if (a.tracing.writes_output) check_output_target("-o", a.output, input_files(description));
  std::vector<std::string> warnings;
  const Scene scene = build_scene(description, &warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  // Again with every texture the build read, whichever file named it.
  if (a.tracing.writes_output) check_output_target("-o", a.output, textures_read(scene));

  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);
  const Tracer tracer(scene, *accel, options, textures);
  if (!a.tracing.writes_output) {  // a helper rank: rank 0 writes the tree
    a.tracing.trace(tracer, options, pixels, {});
    return 0;
  }
  // The scene as seen from the tree's folder, so that the inspector finds it from anywhere.
  TraceHeader header{scene_path_for_tree(a.common.scene_path, a.output), options, accel->name(),
                     a.command_line, *value_in(kSphereTreeContentNames, a.sphere_tree)};
  RayTreeWriter writer(a.output, scene, *accel, header);
  RayCounts counts;
  std::pair<int, int> current{-1, -1};
  try {
    // Inside the try: a tree too large for memory is freed before the message is made.
    const WritePixel write = [&](int x, int y, const Color& value,
                                 const std::vector<RayTree>& samples) {
      current = {x, y};
      writer.write_pixel(x, y, value, samples);
    };
    if (a.tracing.trace) {
      a.tracing.trace(tracer, options, pixels, write);  // shared out (raystep-mpi)
    } else {
      RayTreeRecorder recorder;
      for (const auto& [x, y] : pixels) {
        if (interrupted()) return interrupted_exit();
        current = {x, y};
        const TracedPixel p = trace_pixel(tracer, x, y, options.antialias, recorder, counts);
        write(x, y, p.value, p.samples);
      }
    }
  } catch (const std::bad_alloc&) {
    throw InputError(a.output, "", "a ray tree that fits in memory",
                     "pixel " + std::to_string(current.first) + "," +
                         std::to_string(current.second) + " at --depth " +
                         std::to_string(options.depth) + " needs more than " + memory_limit_text() +
                         "; lower --depth, raise --min-weight or trace fewer pixels");
  }
  uint64_t bytes = 0;
  try {
    bytes = writer.finish();
  } catch (const InputError&) {
    // A signal just before the rename removes the temporary file under the writer's feet.
    if (interrupted()) return interrupted_exit();
    throw;
  }
  std::cerr << "wrote " << a.output << ": " << pixels.size() << " pixel(s), "
            << writer.rays_written() << " rays, " << writer.spheres_written() << " spheres, "
            << bytes << " bytes (" << name_in(kTreeEncodingNames, writer.encoding()) << ")\n";
  std::cout << a.output << "\n";
  return 0;
}

}  // namespace

std::function<int()> add_trace_command(CLI::App& app, const std::string& command_line,
                                       const PixelTracing& tracing) {
  auto args = std::make_shared<TraceArgs>();
  args->command_line = command_line;
  args->tracing = tracing;
  CLI::App* cmd =
      app.add_subcommand("trace", "Record the ray tree of chosen pixels as JSON or CBOR");
  add_common_options(*cmd, args->common);
  cmd->add_option("--pixel", args->pixels, "Pixel X,Y to trace (repeat for more)");
  cmd->add_option("--region", args->region, "Block of pixels X0,Y0,X1,Y1 (corners included)")
      ->expected(4)
      ->delimiter(',');
  cmd->add_option(
         "-o,--output", args->output,
         "Ray-tree file: JSON, or CBOR (the same document in binary) when it ends in .cbor")
      ->required();
  cmd->add_option("--sphere-tree", args->sphere_tree,
                  "Spheres written: tested (by the recorded rays, and their ancestors), all, none")
      ->check(one_of(names_in(kSphereTreeContentNames)));
  return [args] {
    return run_within_limits(args->common.scene_path, [&] { return run_trace(*args); });
  };
}

}  // namespace raystep::cli
