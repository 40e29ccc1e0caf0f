#pragma once
// Units of work 0..count-1 shared among the ranks of an MPI job: rank 0 hands them out one at
// a time, each to the rank that asks next (a rank asks when it has sent back its last one, so a
// slow node or a costly region holds no one else up), and does units itself between requests.
// The results travel as bytes to rank 0, which takes each as it comes. Used for the tiles of
// an image (tile_sharing) and the pixels of a trace (pixel_sharing).
#include <functional>
#include <vector>

#include "mpi_world.hpp"

namespace raystep::distributed {

// Does unit `index` and returns its result as bytes. It calls `answer_others` now and then
// (after a row of a tile), so that on rank 0 the other ranks are not kept waiting for work.
using DoUnit = std::function<std::vector<unsigned char>(
    int index, const std::function<void()>& answer_others)>;
// Rank 0 only: a unit's result, from whichever rank did it, in the order they arrive.
using TakeResult = std::function<void(int index, const std::vector<unsigned char>& result)>;

struct SharingOptions {
  // For the test of a dying rank: this rank aborts after doing its first unit, before sending
  // it (or on its "no more work" if it got none). -1: none. From the environment variable
  // RAYSTEP_MPI_TEST_ABORT_RANK.
  int abort_rank = -1;
  // --sharing-report: rank 0 prints, after the work, what each rank did (docs/distributed.md).
  bool report = false;
  double setup_seconds = 0;  // this rank's, from its start to the agreement (for the report)
};

// Every rank calls it. Returns on every rank only once all have finished, so that a rank that
// died makes the run fail (the launcher ends the job) before rank 0 writes anything.
void share_work(const World& world, int count, const DoUnit& do_unit, const TakeResult& take,
                const SharingOptions& options);

}  // namespace raystep::distributed
