#pragma once
// The command-line program around the engine, shared by `raystep` and `raystep-student`: the
// subcommands, Ctrl-C, and how errors become exit codes. A program adds its own options and
// subcommands through `extend` before parsing, and `before_run` runs after parsing, before the
// chosen subcommand (raystep-student loads the student's plug-ins there).
#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <string>

#include "commands.hpp"

namespace raystep::cli {

struct AppExtension {
  std::function<void(CLI::App& app, std::map<std::string, std::function<int()>>& runners)> extend;
  std::function<void()> before_run;
  ImageRendering rendering;  // how `render` makes its image (raystep-mpi shares it out)
  PixelTracing tracing;      // how `trace` traces its pixels (the same)
};

int run_app(int argc, char** argv, const std::string& name, const std::string& description,
            const AppExtension& extension = {});

}  // namespace raystep::cli
