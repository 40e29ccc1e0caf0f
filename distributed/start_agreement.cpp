#include "start_agreement.hpp"

#include <string>

namespace raystep::distributed {

void StartAgreement::agree(int status) {
  statuses_.assign(world_.size, 0);
  // Blocking: a rank that died before this point ends the whole job (mpirun, srun -K).
  MPI_Allgather(&status, 1, MPI_INT, statuses_.data(), 1, MPI_INT, MPI_COMM_WORLD);
}

void StartAgreement::ready() {
  agree(0);
  for (int r = 0; r < world_.size; ++r) {
    if (statuses_[r] != 0) {
      throw std::runtime_error("rank " + std::to_string(r) +
                               " could not start (its message follows); nothing rendered");
    }
  }
}

void StartAgreement::failed() { agree(1); }

bool StartAgreement::work_started() const {
  if (!settled()) return false;
  for (const int s : statuses_)
    if (s != 0) return false;
  return true;
}

bool StartAgreement::failed_without_root() const {
  return settled() && world_.rank != 0 && statuses_[world_.rank] != 0 && statuses_[0] == 0;
}

}  // namespace raystep::distributed
