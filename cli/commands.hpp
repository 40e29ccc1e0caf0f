#pragma once
#include <CLI/CLI.hpp>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace raystep::cli {

// Each command adds its subcommand and returns what runs it (returning the exit code).
// program: the program's name, words: the command line after it (for the replay command).
std::function<int()> add_render_command(CLI::App& app, const std::string& program,
                                        const std::vector<std::string>& words);
// command_line: the words raystep was called with, recorded in the ray tree for replay.
std::function<int()> add_trace_command(CLI::App& app, const std::string& command_line);

// Exit codes: 0 success, 2 bad input (scene, files, options), 130 interrupted, 1 anything else.
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

// Set by SIGINT; long loops poll it.
bool interrupted();
const std::atomic<bool>* interrupt_flag();

}  // namespace raystep::cli
