#include "mpi_world.hpp"

#include <time.h>
#include <unistd.h>

#include <cstring>

#include "commands.hpp"

namespace raystep::distributed {

namespace {
// Between two polls of a wait: the first polls follow each other at once (an answer often
// comes within microseconds), then each waits 0.1 ms, short against a tile (a millisecond or
// more) and long enough that an idle rank leaves its core to a working one.
class Pause {
 public:
  void operator()() {
    if (++polls_ <= 200) return;
    const timespec pause{0, 100'000};
    ::nanosleep(&pause, nullptr);
  }

 private:
  int polls_ = 0;
};
}  // namespace

// Rank 0 says so; the others, stopped by the same signal, need not say it again.
void stop_if_interrupted() {
  if (!cli::interrupted()) return;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  abandon_job(cli::kExitInterrupted, rank == 0 ? "interrupted: no output written\n" : nullptr);
}

World World::of(MPI_Comm comm) {
  World w;
  MPI_Comm_rank(comm, &w.rank);
  MPI_Comm_size(comm, &w.size);
  return w;
}

void abandon_job(int code, const char* message) {
  // Straight to the file descriptor: on a helper rank std::cerr is captured (helper_output).
  if (message) (void)!::write(STDERR_FILENO, message, std::strlen(message));
  MPI_Abort(MPI_COMM_WORLD, code);
  ::_exit(code);  // MPI_Abort does not return; this is in case an implementation does
}

void wait_for(MPI_Request& request) {
  Pause pause;
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    stop_if_interrupted();
    pause();
  }
}

bool message_waiting(int source, int tag, MPI_Status& status) {
  int waiting = 0;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &waiting, &status);
  return waiting != 0;
}

void wait_for_message(int source, int tag) {
  Pause pause;
  MPI_Status status;
  while (!message_waiting(source, tag, status)) {
    stop_if_interrupted();
    pause();
  }
}

std::vector<unsigned char> receive_bytes(int source, int tag, MPI_Status& status) {
  Pause pause;
  while (!message_waiting(source, tag, status)) {
    stop_if_interrupted();
    pause();
  }
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<unsigned char> bytes(static_cast<size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

void send_bytes(const std::vector<unsigned char>& bytes, int dest, int tag) {
  MPI_Request request;
  MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD,
            &request);
  wait_for(request);
}

void send_int(int value, int dest, int tag) {
  MPI_Request request;
  MPI_Isend(&value, 1, MPI_INT, dest, tag, MPI_COMM_WORLD, &request);
  wait_for(request);
}

int receive_int(int source, int tag) {
  int value = 0;
  MPI_Request request;
  MPI_Irecv(&value, 1, MPI_INT, source, tag, MPI_COMM_WORLD, &request);
  wait_for(request);
  return value;
}

void barrier() {
  MPI_Request request;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  wait_for(request);
}

}  // namespace raystep::distributed
