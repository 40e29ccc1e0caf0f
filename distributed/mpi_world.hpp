#pragma once
// The few MPI calls raystep-mpi makes, wrapped so that no wait is blind: every wait polls,
// and gives up the whole job when Ctrl-C (or SIGTERM from mpirun or Slurm) arrives, rather
// than sitting in a blocking receive that a signal cannot end.
#include <mpi.h>

#include <vector>

namespace raystep::distributed {

// Tags of the messages; rank 0 is the one that hands out work and gathers results.
enum Tag : int {
  kTagRequest = 1,  // helper -> 0: "give me work", with the result of the last unit (or empty)
  kTagWork = 2,     // 0 -> helper: an int32, the unit to do next, or -1: no more work
};

struct World {
  int rank = 0;
  int size = 1;
  static World of(MPI_Comm comm);
  bool is_root() const { return rank == 0; }
};

// Ends every rank of the job at once (MPI_Abort) with `code`: for a Ctrl-C, or an error on one
// rank while the others wait for it. Prints `message` first, once, from the rank that calls.
[[noreturn]] void abandon_job(int code, const char* message);

// Ends the job (exit code 130) when a stop request (signal) has come; else returns at once.
void stop_if_interrupted();

// Polls until `request` completes; a stop request (signal) abandons the job with exit code 130.
void wait_for(MPI_Request& request);

// Polls for any message to this rank; returns false when none is waiting.
bool message_waiting(int source, int tag, MPI_Status& status);

// Waits (polling, as wait_for) until a message of `tag` from `source` is waiting.
void wait_for_message(int source, int tag);

// Waits (polling, as wait_for) for a message of `tag` from `source`, and receives its bytes.
std::vector<unsigned char> receive_bytes(int source, int tag, MPI_Status& status);

void send_bytes(const std::vector<unsigned char>& bytes, int dest, int tag);
void send_int(int value, int dest, int tag);
int receive_int(int source, int tag);

// All ranks reach this point (MPI_Ibarrier, polled) before any goes on.
void barrier();

}  // namespace raystep::distributed
