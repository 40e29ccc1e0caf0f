// raystep-mpi: raystep's render (and trace) spread over the ranks of an MPI job, the same
// image bit for bit as one process (docs/distributed.md).
//   mpirun -n 8 raystep-mpi render scenes/showcase.json -o out/showcase.exr --aa
// Every rank parses the same command line and loads and builds the same scene; the command's
// code is raystep's own (cli/), with the step that makes the image replaced by tile sharing.
#include <mpi.h>

#include <cstdlib>
#include <exception>
#include <new>
#include <string>

#include "app.hpp"
#include "core/error.hpp"
#include "core/temp_file.hpp"
#include "helper_output.hpp"
#include "mpi_world.hpp"
#include "pixel_sharing.hpp"
#include "start_agreement.hpp"
#include "tile_sharing.hpp"

namespace {

using namespace raystep;
using namespace raystep::distributed;

// RAYSTEP_MPI_TEST_ABORT_RANK=N makes rank N die after its first tile (tests/distributed/).
int abort_rank_from_environment() {
  const char* value = std::getenv("RAYSTEP_MPI_TEST_ABORT_RANK");
  return value && *value ? std::atoi(value) : -1;
}

// The exit code run_app gives an error (cli/app.cpp): 2 for bad input, 1 for the rest.
int exit_code_of(const std::exception_ptr& error, std::string& message) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    message = e.what();
    return cli::kExitBadInput;
  } catch (const std::bad_alloc&) {
    message = "out of memory";
    return cli::kExitBadInput;
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = "unknown error";
  }
  return 1;
}

// A command run so that no rank ever waits for one that has given up. An error before the
// ranks agree to start takes part in the agreement (every rank then stops, and the message is
// shown once). An error after it, on any rank, ends the whole job at once (MPI_Abort) with
// that rank's message: the others would otherwise wait for its tiles, or it for theirs.
std::function<int()> guarded(std::function<int()> run, StartAgreement& agreement,
                             const World& world) {
  return [run = std::move(run), &agreement, world] {
    int code = 0;
    try {
      code = run();
    } catch (...) {
      if (!agreement.work_started()) {  // before the work, or the agreement said no
        if (!agreement.settled()) agreement.failed();
        throw;
      }
      std::string message;
      const int error_code = exit_code_of(std::current_exception(), message);
      const std::string rank = world.is_root() ? "" : "rank " + std::to_string(world.rank) + ": ";
      remove_all_uncommitted_temp_files();
      abandon_job(error_code, ("error: " + rank + message + "\n").c_str());
    }
    // Returned without reaching the shared work: the others must not wait for this rank.
    if (!agreement.settled()) agreement.failed();
    return code;
  };
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const double started = MPI_Wtime();
  const World world = World::of(MPI_COMM_WORLD);
  int code = 0;
  {
    HelperOutput output(!world.is_root());
    StartAgreement agreement(world);
    SharingOptions sharing;
    int tile_side = kTileSide;
    sharing.abort_rank = abort_rank_from_environment();

    // Both commands: check what only raystep-mpi rejects, agree that every rank is ready,
    // then share the work.
    const auto shared = [&](const RenderOptions& options, const auto& work) {
      if (options.threads > 1) {
        throw InputError("command line", "--threads",
                         "0 or 1: raystep-mpi traces with one thread per rank (start one rank "
                         "per core)",
                         std::to_string(options.threads));
      }
      if (!agreement.settled()) {  // once: before the first frame
        sharing.setup_seconds = MPI_Wtime() - started;
        agreement.ready();
      }
      return work();
    };
    cli::AppExtension extension;
    extension.rendering.writes_output = world.is_root();
    extension.rendering.render = [&](const Scene& scene, const Accelerator& accel,
                                     const RenderOptions& options, const TextureSampler& textures,
                                     RenderStats& stats, const RenderControl& control) {
      return shared(options, [&] {
        return render_shared(world, scene, accel, options, textures, stats, control, sharing,
                             tile_side);
      });
    };
    extension.tracing.writes_output = world.is_root();
    extension.tracing.trace = [&](const Tracer& tracer, const RenderOptions& options,
                                  const std::vector<std::pair<int, int>>& pixels,
                                  const cli::WritePixel& write) {
      shared(options, [&] {
        trace_shared(world, tracer, pixels, options.antialias, write, sharing);
        return 0;
      });
    };
    extension.extend = [&](CLI::App& app, std::map<std::string, std::function<int()>>& runners) {
      for (const char* command : {"render", "trace"}) {
        app.get_subcommand(command)->add_flag(
            "--sharing-report", sharing.report,
            "After the work, print what each rank did: units, busy time, setup time, bytes sent");
      }
      app.get_subcommand("render")
          ->add_option("--tile-size", tile_side, "Side of the tiles handed out, in pixels")
          ->check(CLI::Range(1, 4096))
          ->capture_default_str();
      for (auto& [name, run] : runners) run = guarded(run, agreement, world);
    };
    code = cli::run_app(
        argc, argv, "raystep-mpi",
        "raystep-mpi: raystep's render and trace spread over the ranks of an MPI job", extension);
    if (code != 0 && agreement.failed_without_root()) output.release(world.rank);
  }
  MPI_Finalize();
  return code;
}
