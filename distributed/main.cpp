// raystep-mpi: raystep's render (and trace) spread over the ranks of an MPI job, the same
// image bit for bit as one process (docs/distributed.md).
//   mpirun -n 8 raystep-mpi render scenes/showcase.json -o out/showcase.exr --aa
// Every rank parses the same command line and loads and builds the same scene; the command's
// code is raystep's own (cli/), with the step that makes the image replaced by tile sharing.
#include <mpi.h>

#include <cstdlib>
#include <exception>
#include <string>

#include "app.hpp"
#include "core/error.hpp"
#include "helper_output.hpp"
#include "mpi_world.hpp"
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

// Where a rank is in the run: before the agreement, its failure must take part in it; while
// the work is shared, its failure must end every rank, or they would wait for it for ever.
struct RunPhase {
  bool sharing = false;
};

std::function<int()> guarded(std::function<int()> run, StartAgreement& agreement, RunPhase& phase,
                             const World& world) {
  return [run = std::move(run), &agreement, &phase, world] {
    int code = 0;
    try {
      code = run();
    } catch (...) {
      if (!agreement.settled()) {
        agreement.failed();
      } else if (phase.sharing) {
        std::string message = "error: rank " + std::to_string(world.rank) + ": ";
        try {
          throw;
        } catch (const std::exception& e) {
          message += e.what();
        } catch (...) {
          message += "unknown error";
        }
        abandon_job(1, (message + "\n").c_str());
      }
      throw;
    }
    // Returned without reaching the shared work: the others must not wait for this rank.
    if (!agreement.settled()) agreement.failed();
    return code;
  };
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const World world = World::of(MPI_COMM_WORLD);
  int code = 0;
  {
    HelperOutput output(!world.is_root());
    StartAgreement agreement(world);
    RunPhase phase;
    SharingOptions sharing;
    sharing.abort_rank = abort_rank_from_environment();

    cli::AppExtension extension;
    extension.rendering.writes_output = world.is_root();
    extension.rendering.render = [&](const Scene& scene, const Accelerator& accel,
                                     const RenderOptions& options, const TextureSampler& textures,
                                     RenderStats& stats, const RenderControl& control) {
      if (options.threads > 1) {
        throw InputError("command line", "--threads",
                         "0 or 1: raystep-mpi traces with one thread per rank (start one rank "
                         "per core)",
                         std::to_string(options.threads));
      }
      agreement.ready();
      phase.sharing = true;
      auto image = render_shared(world, scene, accel, options, textures, stats, control, sharing);
      phase.sharing = false;
      return image;
    };
    extension.extend = [&](CLI::App&, std::map<std::string, std::function<int()>>& runners) {
      for (auto& [name, run] : runners) run = guarded(run, agreement, phase, world);
    };
    code = cli::run_app(argc, argv, "raystep-mpi",
                        "raystep-mpi: raystep's render spread over the ranks of an MPI job",
                        extension);
    if (code != 0 && agreement.failed_without_root()) output.release(world.rank);
  }
  MPI_Finalize();
  return code;
}
