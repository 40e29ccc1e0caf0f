#include "app.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>

#include "command_line_errors.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/temp_file.hpp"
#include "core/version.hpp"

namespace raystep::cli {

namespace {

// The signal that asked the run to stop, so that the exit code says which (128 + its number,
// as a shell reports a process killed by it); 0 while none has.
volatile sig_atomic_t g_stop_signal = 0;

// SIGINT, SIGTERM, SIGHUP: the polite requests to stop (Ctrl-C, timeout(1) and kill, a closed
// terminal). Async-signal-safe only: remove unfinished output files and ask the render to
// stop; a second request exits at once.
void on_stop_request(int signal_number) {
  if (g_stop_signal == 0) g_stop_signal = signal_number;
  remove_all_uncommitted_temp_files();
  if (raystep::request_interrupt())
    ::_exit(signal_number == SIGINT ? kExitInterrupted : 128 + signal_number);
}

// Every other signal whose default is to end the process: SIGXFSZ (a write beyond ulimit -f),
// SIGPIPE, SIGQUIT, SIGALRM, SIGUSR1, ..., and the crashes (SIGSEGV, SIGABRT from
// std::terminate, ...). Remove the unfinished files, then die of the same signal as before,
// with its core dump if it makes one: SA_RESETHAND has put the default action back already,
// and the signal is delivered again when the handler returns (or the fault repeats).
void on_fatal_signal(int signal_number) {
  remove_all_uncommitted_temp_files();
  ::raise(signal_number);
}

// Stopped by SIGTERM or SIGHUP rather than Ctrl-C: the exit code says which, as a shell
// reports a process killed by that signal.
int interrupted_exit_code() {
  return g_stop_signal == 0 || g_stop_signal == SIGINT ? kExitInterrupted : 128 + g_stop_signal;
}

void install_signal_handlers() {
  struct sigaction stop {};
  stop.sa_handler = on_stop_request;
  sigemptyset(&stop.sa_mask);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &stop, nullptr);

  struct sigaction fatal {};
  fatal.sa_handler = on_fatal_signal;
  fatal.sa_flags = SA_RESETHAND;
  sigemptyset(&fatal.sa_mask);
  for (const int s : {SIGXFSZ, SIGXCPU, SIGPIPE, SIGQUIT, SIGALRM, SIGVTALRM, SIGPROF, SIGUSR1,
                      SIGUSR2, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGSYS}) {
    ::sigaction(s, &fatal, nullptr);
  }
}

// Memory kept back for the way out of an out-of-memory error. When operator new fails it calls
// this handler, which gives the reserve back and throws std::bad_alloc: the unwinding that
// follows may itself allocate (nlohmann's json destructors do, and a throw from a destructor
// is std::terminate), and so does the error message. Freed once; later failures just throw.
constexpr size_t kMemoryReserve = 32 << 20;
std::atomic<void*> g_memory_reserve{nullptr};

void on_out_of_memory() {
  std::free(g_memory_reserve.exchange(nullptr));
  throw std::bad_alloc();
}

}  // namespace

bool interrupted() { return raystep::interrupt_requested(); }
const std::atomic<bool>* interrupt_flag() { return raystep::interrupt_flag(); }

int run_app(int argc, char** argv, const std::string& name, const std::string& description,
            const AppExtension& extension) {
  install_signal_handlers();
  g_memory_reserve = std::malloc(kMemoryReserve);
  std::set_new_handler(on_out_of_memory);
  CLI::App app{description};
  app.require_subcommand(1);
  app.set_version_flag(
      "--version",
      [name] {
        return version_text(name, {{"CLI11", CLI11_VERSION}});
      },
      "Print the version of raystep and of the libraries it uses, and exit");
  std::map<std::string, std::function<int()>> runners;
  std::vector<std::string> words(argv + 1, argv + argc);
  std::string command_line = name;
  for (const auto& w : words) command_line += " " + w;
  runners["render"] = add_render_command(app, name, words, extension.rendering);
  runners["trace"] = add_trace_command(app, command_line, extension.tracing);
  if (extension.extend) extension.extend(app, runners);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << command_line_error(e, app, name) << "\n";
    return kExitBadInput;
  }
  try {
    if (extension.before_run) extension.before_run();
    for (auto* sub : app.get_subcommands()) {
      const int code = runners.at(sub->get_name())();
      return code == kExitInterrupted ? interrupted_exit_code() : code;
    }
  } catch (const raystep::InputError& e) {
    // Ctrl-C stops a load half-way (the mesh importer, a texture, a mesh scan) with an
    // InputError whose found is "interrupted": no bad input, so it exits as interrupted.
    if (raystep::interrupt_requested()) {
      std::cerr << "interrupted: " << e.what() << "\n";
      return interrupted_exit_code();
    }
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: expected a run that fits in " << memory_limit_text()
              << ", found it does not; lower the image size, --depth or the scene's detail\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    // A long step without an input file of its own (the BVH build) stops on Ctrl-C this way.
    if (raystep::interrupt_requested()) {
      std::cerr << "interrupted: " << e.what() << "\n";
      return interrupted_exit_code();
    }
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace raystep::cli
