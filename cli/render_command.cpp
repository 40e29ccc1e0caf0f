#include <algorithm>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "common_options.hpp"
#include "core/error.hpp"
#include "core/image.hpp"
#include "frame_sequence.hpp"
#include "progress.hpp"
#include "render/renderer.hpp"
#include "scene/build.hpp"
#include "scene/scene_json.hpp"

namespace raystep::cli {

namespace {

struct RenderArgs {
  CommonOptions common;
  std::string output;
  std::string save_scene;
  std::string output_transform = "srgb";
  int bit_depth = 0;  // 0: the format's usual depth
  bool quiet = false;
  int frames = 0;                  // --frames: 0 renders one image to -o (frame_sequence.hpp)
  std::string program;             // raystep or raystep-student, for the replay command
  std::vector<std::string> words;  // the command line after the program, for the replay command
  ImageRendering rendering;
};

// The command that replays one pixel, printed when a render meets an impossible value: the
// same words, with `trace` for `render`, the pixel, and a ray-tree file for the image.
std::string replay_command(const std::string& program, const std::vector<std::string>& args, int x,
                           int y) {
  std::string cmd = program;
  bool command_seen = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "render" && !command_seen) {
      // In place, so that options before the command (raystep-student's --plug-in) stay there.
      cmd += " trace";
      command_seen = true;
      continue;
    }
    if (a == "-q" || a == "--quiet") continue;
    if (a == "-o" || a == "--output" || a == "--save-scene" || a == "--frames") {
      ++i;  // and its value
      continue;
    }
    if (a.rfind("--output=", 0) == 0 || a.rfind("--save-scene=", 0) == 0 ||
        a.rfind("--frames=", 0) == 0)
      continue;
    const bool plain =
        a.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_=.,/+:") ==
        std::string::npos;
    cmd += " " + (plain ? a : "'" + a + "'");
  }
  return cmd + " --pixel " + std::to_string(x) + "," + std::to_string(y) + " -o pixel.json";
}

// Before any work: -o and --save-scene may be written, and neither is an input or the other.
// The images the run writes: -o, or with --frames one file per frame.
std::vector<std::string> image_paths(const RenderArgs& a) {
  if (a.frames == 0) return {a.output};
  std::vector<std::string> paths;
  for (int k = 1; k <= a.frames; ++k) paths.push_back(frame_path(a.output, k));
  return paths;
}

void check_outputs(const RenderArgs& a, const SceneDescription& description,
                   const std::vector<std::string>& images) {
  std::vector<RunFile> others = input_files(description);
  if (!a.save_scene.empty()) others.push_back({a.save_scene, "the scene file of --save-scene"});
  for (const auto& image : images) check_output_target("-o", image, others);
  if (a.save_scene.empty()) return;
  others.pop_back();
  for (const auto& image : images) others.push_back({image, "an image of -o"});
  check_output_target("--save-scene", a.save_scene, others);
}

// How -o is written (docs/images.md), checked before any work: a bit depth the format cannot
// hold fails here, not after the render.
ImageEncoding image_encoding(const RenderArgs& a) {
  ImageEncoding encoding;
  encoding.transfer = a.output_transform == "linear" ? Transfer::linear : Transfer::srgb;
  encoding.bits = a.bit_depth;
  const std::vector<int> depths = bit_depths(a.output);
  if (a.bit_depth != 0 && std::find(depths.begin(), depths.end(), a.bit_depth) == depths.end()) {
    throw InputError("command line", "--bit-depth", bit_depths_words(a.output),
                     std::to_string(a.bit_depth));
  }
  return encoding;
}

// One image of the run: the scene built from `description`, rendered (here, or shared out by
// raystep-mpi) and written to `path`. Returns the exit code.
int render_one(const RenderArgs& a, const SceneDescription& description, const std::string& path,
               const RenderOptions& options, const ImageEncoding& encoding) {
  std::vector<std::string> warnings;
  const Scene scene = build_scene(description, &warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  // Again with every texture the build read, whichever file named it (check_outputs).
  if (a.rendering.writes_output) check_output_target("-o", path, textures_read(scene));
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);

  ProgressBar bar(!a.quiet && a.rendering.writes_output);
  RenderControl control;
  control.cancel = interrupt_flag();
  control.progress = [&](int done, int total, uint64_t rays) { bar.update(done, total, rays); };
  RenderStats stats;
  const std::optional<Image> rendered =
      a.rendering.render ? a.rendering.render(scene, *accel, options, textures, stats, control)
                         : render_image(scene, *accel, options, textures, &stats, control);
  bar.finish();
  if (!rendered) return 0;  // a helper rank: rank 0 writes the image
  const Image& image = *rendered;
  if (stats.cancelled || interrupted()) {
    std::cerr << "interrupted: no image written\n";
    return kExitInterrupted;
  }
  try {
    write_image(path, image, encoding);
  } catch (const InputError&) {
    // Ctrl-C while writing removes the temporary file under the writer's feet.
    if (interrupted()) {
      std::cerr << "interrupted: no image written\n";
      return kExitInterrupted;
    }
    throw;
  }
  if (!a.quiet) {
    std::cerr << render_summary(image.width(), image.height(), stats.seconds, stats.counts,
                                accel->name())
              << "\n";
  }
  if (!stats.bad_pixels.empty()) {
    const auto [x, y] = stats.bad_pixels.front();
    std::cerr << "error: " << stats.bad_pixels.size()
              << " pixel(s) came out NaN, infinite or negative; replay the first with:\n  "
              << replay_command(a.program, a.words, x, y) << "\n";
    return 1;
  }
  std::cout << path << "\n";
  return 0;
}

int run_render(const RenderArgs& a) {
  const RenderOptions options = to_render_options(a.common);
  if (!can_write_image(a.output)) {
    throw InputError(
        "command line", "-o",
        "an image file name whose extension raystep (PNG, PPM, PFM) or OpenImageIO can write",
        "\"" + a.output + "\"");
  }
  const ImageEncoding encoding = image_encoding(a);
  SceneDescription description = load_and_move(a.common);
  const std::vector<std::string> images = image_paths(a);
  const bool writes = a.rendering.writes_output;
  if (writes) check_outputs(a, description, images);
  if (writes && !a.save_scene.empty()) save_scene_description(a.save_scene, description);
  int code = 0;
  for (size_t k = 0; k < images.size(); ++k) {
    if (k > 0) apply_moves(a.common.moves, description);  // frame k + 1: once more
    const int frame_code = render_one(a, description, images[k], options, encoding);
    if (frame_code == kExitInterrupted) return frame_code;
    code = std::max(code, frame_code);  // a frame with NaN pixels: the others still render
  }
  return code;
}

}  // namespace

std::function<int()> add_render_command(CLI::App& app, const std::string& program,
                                        const std::vector<std::string>& words,
                                        const ImageRendering& rendering) {
  auto args = std::make_shared<RenderArgs>();
  args->program = program;
  args->words = words;
  args->rendering = rendering;
  CLI::App* cmd = app.add_subcommand("render", "Render a scene to an image file");
  add_common_options(*cmd, args->common);
  cmd->add_option("-o,--output", args->output,
                  "Image file; its extension picks the format (png, exr, tif, jpg, ...)")
      ->required();
  cmd->add_option("--output-transform", args->output_transform,
                  "How 8- and 16-bit files hold the light: srgb (the sRGB curve, as every screen "
                  "expects) or linear (the values as computed, as the original did); float "
                  "formats (exr, hdr, pfm) always hold the light itself")
      ->check(CLI::IsMember({"srgb", "linear"}))
      ->default_str("srgb");
  cmd->add_option("--bit-depth", args->bit_depth,
                  "Bits per channel: 8 or 16 for png, 8, 16 or 32 (floats) for tif, 32 or 16 "
                  "(half floats) for exr; default: 8, 16 for tif, 32 for float formats")
      ->check(CLI::IsMember({8, 16, 32}));
  cmd->add_option("--save-scene", args->save_scene, "Also save the scene, moves applied, as JSON");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar or summary");
  cmd->add_option("--frames", args->frames,
                  "Render a sequence of this many frames, the moves applied once more in each "
                  "(frame k has them k times), to -o numbered: OUT_0001.png, ...")
      ->check(CLI::Range(1, kMaxFrames));
  return [args] {
    return run_within_limits(args->common.scene_path, [&] { return run_render(*args); });
  };
}

}  // namespace raystep::cli
