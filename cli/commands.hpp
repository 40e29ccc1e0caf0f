#pragma once
#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "render/renderer.hpp"
#include "trace/ray_tree.hpp"

namespace raystep::cli {

// How `render` turns the built scene into its image. By default this process renders it
// (render_image) and writes it. raystep-mpi (distributed/) runs the same command on every rank
// and shares the tiles out: rank 0 gets the image and writes it; the other ranks, helpers,
// neither check nor write the output and get no image.
struct ImageRendering {
  bool writes_output = true;  // false on a helper: -o and --save-scene are rank 0's business
  std::function<std::optional<Image>(const Scene&, const Accelerator&, const RenderOptions&,
                                     const TextureSampler&, RenderStats&, const RenderControl&)>
      render;  // empty: render_image
};

// How `trace` traces its pixels. By default this process traces them one by one and writes each
// as it comes. raystep-mpi shares them out: every rank calls `trace` with the pixels, in order;
// on rank 0 it hands `write` each pixel, in that order, from whichever rank traced it; the other
// ranks, helpers, neither check nor write the output and get no `write`.
using WritePixel =
    std::function<void(int x, int y, const Color& value, const std::vector<RayTree>& samples)>;
struct PixelTracing {
  bool writes_output = true;
  std::function<void(const Tracer&, const RenderOptions&,
                     const std::vector<std::pair<int, int>>& pixels, const WritePixel& write)>
      trace;  // empty: traced here, one by one
};

// Each command adds its subcommand and returns what runs it (returning the exit code).
// program: the program's name, words: the command line after it (for the replay command).
std::function<int()> add_render_command(CLI::App& app, const std::string& program,
                                        const std::vector<std::string>& words,
                                        const ImageRendering& rendering = {});
// command_line: the words raystep was called with, recorded in the ray tree for replay.
std::function<int()> add_trace_command(CLI::App& app, const std::string& command_line,
                                       const PixelTracing& tracing = {});

// Exit codes: 0 success, 2 bad input (scene, files, options), 130 interrupted, 1 anything else.
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

// Set by SIGINT; long loops poll it.
bool interrupted();
const std::atomic<bool>* interrupt_flag();

}  // namespace raystep::cli
