#include <algorithm>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "common_options.hpp"
#include "core/error.hpp"
#include "core/image.hpp"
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
    if (a == "-o" || a == "--output" || a == "--save-scene") {
      ++i;  // and its value
      continue;
    }
    if (a.rfind("--output=", 0) == 0 || a.rfind("--save-scene=", 0) == 0) continue;
    const bool plain =
        a.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_=.,/+:") ==
        std::string::npos;
    cmd += " " + (plain ? a : "'" + a + "'");
  }
  return cmd + " --pixel " + std::to_string(x) + "," + std::to_string(y) + " -o pixel.json";
}

// Before any work: -o and --save-scene may be written, and neither is an input or the other.
void check_outputs(const RenderArgs& a, const SceneDescription& description) {
  std::vector<RunFile> others = input_files(description);
  if (!a.save_scene.empty()) others.push_back({a.save_scene, "the scene file of --save-scene"});
  check_output_target("-o", a.output, others);
  if (a.save_scene.empty()) return;
  others.back() = {a.output, "the image of -o"};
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

int run_render(const RenderArgs& a) {
  const RenderOptions options = to_render_options(a.common);
  if (!can_write_image(a.output)) {
    throw InputError("command line", "-o",
                     "an image file name whose extension OpenImageIO can write",
                     "\"" + a.output + "\"");
  }
  const ImageEncoding encoding = image_encoding(a);
  SceneDescription description = load_and_move(a.common);
  const bool writes = a.rendering.writes_output;
  if (writes) check_outputs(a, description);
  if (writes && !a.save_scene.empty()) save_scene_description(a.save_scene, description);
  std::vector<std::string> warnings;
  const Scene scene = build_scene(description, &warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);

  ProgressBar bar(!a.quiet && writes);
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
    write_image(a.output, image, encoding);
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
  std::cout << a.output << "\n";
  return 0;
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
  return [args] { return run_render(*args); };
}

}  // namespace raystep::cli
