#include "app.hpp"

#include <unistd.h>

#include <csignal>
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/temp_file.hpp"

namespace raystep::cli {

namespace {
void on_sigint(int) {
  // Async-signal-safe only: remove unfinished output files; a second Ctrl-C exits at once.
  remove_all_uncommitted_temp_files();
  if (raystep::request_interrupt()) ::_exit(kExitInterrupted);
}
}  // namespace

bool interrupted() { return raystep::interrupt_requested(); }
const std::atomic<bool>* interrupt_flag() { return raystep::interrupt_flag(); }

int run_app(int argc, char** argv, const std::string& name, const std::string& description,
            const AppExtension& extension) {
  std::signal(SIGINT, on_sigint);
  CLI::App app{description};
  app.require_subcommand(1);
  std::map<std::string, std::function<int()>> runners;
  std::vector<std::string> words(argv + 1, argv + argc);
  std::string command_line = name;
  for (const auto& w : words) command_line += " " + w;
  runners["render"] = add_render_command(app, name, words);
  runners["trace"] = add_trace_command(app, command_line);
  if (extension.extend) extension.extend(app, runners);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  try {
    if (extension.before_run) extension.before_run();
    for (auto* sub : app.get_subcommands()) return runners.at(sub->get_name())();
  } catch (const raystep::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace raystep::cli
