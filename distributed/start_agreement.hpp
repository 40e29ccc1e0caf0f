#pragma once
// Before any work is shared, every rank has loaded the scene and built its accelerator, or
// failed to. The ranks agree on which (one MPI_Allgather of a status each), so that a bad
// scene or option makes every rank stop, none waits for another that will never come, and the
// message is printed once: by rank 0, or, when only some other rank failed (a file missing on
// one node), by that rank.
#include <stdexcept>
#include <vector>

#include "mpi_world.hpp"

namespace raystep::distributed {

class StartAgreement {
 public:
  explicit StartAgreement(const World& world) : world_(world) {}

  // Every rank calls exactly one of these, once. ready() throws (a std::runtime_error naming
  // the first rank that failed) when some other rank called failed().
  void ready();
  void failed();

  bool settled() const { return !statuses_.empty(); }
  // Every rank was ready: the work has begun.
  bool work_started() const;
  // Failed here while rank 0 did not: this rank's own message is the one to show.
  bool failed_without_root() const;

 private:
  void agree(int status);
  World world_;
  std::vector<int> statuses_;  // per rank: 0 ready, 1 failed; empty until agreed
};

}  // namespace raystep::distributed
