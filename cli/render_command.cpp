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
  bool quiet = false;
};

// The command that replays one pixel, printed when a render meets an impossible value.
std::string replay_command(const RenderArgs& a, int x, int y) {
  std::string cmd = "raystep trace " + a.common.scene_path + " --pixel " + std::to_string(x) + "," +
                    std::to_string(y) + " --stage " + a.common.stage + " --depth " +
                    std::to_string(a.common.depth) + " --transparency " + a.common.transparency +
                    " --accel " + a.common.accel;
  if (a.common.no_shadows) cmd += " --no-shadows";
  if (a.common.aa) cmd += " --aa";
  if (a.common.width) cmd += " --width " + std::to_string(a.common.width);
  if (a.common.height) cmd += " --height " + std::to_string(a.common.height);
  return cmd + " -o pixel.json";
}

int run_render(const RenderArgs& a) {
  const RenderOptions options = to_render_options(a.common);
  if (!can_write_image(a.output)) {
    throw InputError("command line", "-o", "an image file name whose extension OpenImageIO can write",
                     "\"" + a.output + "\"");
  }
  SceneDescription description = load_and_move(a.common);
  if (!a.save_scene.empty()) save_scene_description(a.save_scene, description);
  std::vector<std::string> warnings;
  const Scene scene = build_scene(description, &warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  const auto accel = make_accelerator(scene, options);
  const TextureSampler textures(scene, options.texture_filter);

  ProgressBar bar(!a.quiet);
  RenderControl control;
  control.cancel = interrupt_flag();
  control.progress = [&](int done, int total, const RayCounts& c) { bar.update(done, total, c); };
  RenderStats stats;
  const Image image = render_image(scene, *accel, options, textures, &stats, control);
  bar.finish();
  if (stats.cancelled || interrupted()) {
    std::cerr << "interrupted: no image written\n";
    return kExitInterrupted;
  }
  write_image(a.output, image);
  if (!a.quiet) {
    std::cerr << render_summary(image.width(), image.height(), stats.seconds, stats.counts,
                                accel->name())
              << "\n";
  }
  if (!stats.bad_pixels.empty()) {
    const auto [x, y] = stats.bad_pixels.front();
    std::cerr << "error: " << stats.bad_pixels.size()
              << " pixel(s) came out NaN, infinite or negative; replay the first with:\n  "
              << replay_command(a, x, y) << "\n";
    return 1;
  }
  std::cout << a.output << "\n";
  return 0;
}

}  // namespace

std::function<int()> add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene to an image file");
  add_common_options(*cmd, args->common);
  cmd->add_option("-o,--output", args->output, "Image file; its extension picks the format (png, exr, tif, jpg, ...)")
      ->required();
  cmd->add_option("--save-scene", args->save_scene, "Also save the scene, moves applied, as JSON");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar or summary");
  return [args] { return run_render(*args); };
}

}  // namespace raystep::cli
