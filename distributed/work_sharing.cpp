#include "work_sharing.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace raystep::distributed {

namespace {

// Requests each helper keeps open: while it works on one unit, the next is already on its
// way, so that it never waits for rank 0 to answer (rank 0 answers between rows of its own
// tiles, and a loaded node can be slow to wake a waiting rank).
constexpr int kUnitsInFlight = 2;

// A request carries the result of the rank's last unit: its index (4 bytes), then its bytes.
// The first request of a rank is empty.
std::vector<unsigned char> request_with(int index, const std::vector<unsigned char>& result) {
  std::vector<unsigned char> bytes(sizeof(int32_t) + result.size());
  const int32_t i = index;
  std::memcpy(bytes.data(), &i, sizeof i);
  std::memcpy(bytes.data() + sizeof i, result.data(), result.size());
  return bytes;
}

class Dispatcher {
 public:
  Dispatcher(const World& world, int count, const TakeResult& take)
      : count_(count), take_(take), requests_open_((world.size - 1) * kUnitsInFlight) {}

  bool units_left() const { return next_ < count_; }
  int take_unit() { return next_++; }
  bool helpers_asking() const { return requests_open_ > 0; }

  // Answers every request waiting now: takes its result, sends the next unit or "no more
  // work" (-1). Returns whether there was any.
  bool answer_waiting() {
    bool any = false;
    MPI_Status status;
    while (message_waiting(MPI_ANY_SOURCE, kTagRequest, status)) {
      any = true;
      const auto start = std::chrono::steady_clock::now();
      const std::vector<unsigned char> bytes =
          receive_bytes(status.MPI_SOURCE, kTagRequest, status);
      if (!bytes.empty()) {
        if (bytes.size() < sizeof(int32_t)) throw std::runtime_error("a rank sent a short result");
        int32_t index = 0;
        std::memcpy(&index, bytes.data(), sizeof index);
        if (index < 0 || index >= count_)
          throw std::runtime_error("a rank sent a unit never given");
        take_(index, std::vector<unsigned char>(bytes.begin() + sizeof index, bytes.end()));
      }
      const int next = units_left() ? take_unit() : -1;
      if (next < 0) --requests_open_;  // that request is closed: the rank stops asking
      send_int(next, status.MPI_SOURCE, kTagWork);
      ++answered_;
      answer_seconds_ +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return any;
  }
  // Requests answered, and the time taken: receiving, placing the result, replying.
  int answered() const { return answered_; }
  double answer_seconds() const { return answer_seconds_; }

 private:
  int count_;
  const TakeResult& take_;
  int next_ = 0;
  int requests_open_;
  int answered_ = 0;
  double answer_seconds_ = 0;  // requests that will still come, each to be answered -1 in the end
};

// What one rank did, for --sharing-report.
// busy_seconds is wall time doing units; cpu_seconds the CPU time this thread spent on them,
// which a loaded machine (other programs on the same cores) does not inflate.
// On rank 0, answered and answer_seconds: the requests it answered and the time that took.
struct RankWork {
  double units = 0, busy_seconds = 0, cpu_seconds = 0, bytes_sent = 0, setup_seconds = 0;
  double answered = 0, answer_seconds = 0;
};
constexpr int kRankWorkFields = 7;

double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Gathers every rank's RankWork at rank 0 (a collective: every rank calls it) and prints them.
void report(const World& world, const RankWork& mine, double seconds, bool print) {
  std::vector<RankWork> all(world.size);
  MPI_Gather(&mine, kRankWorkFields, MPI_DOUBLE, all.data(), kRankWorkFields, MPI_DOUBLE, 0,
             MPI_COMM_WORLD);
  if (!world.is_root() || !print) return;
  double units = 0, bytes = 0;
  for (const auto& w : all) units += w.units, bytes += w.bytes_sent;
  std::fprintf(stderr, "sharing: %g units in %.3f s over %d rank(s)\n", units, seconds, world.size);
  for (int r = 0; r < world.size; ++r) {
    const RankWork& w = all[r];
    std::fprintf(stderr,
                 "  rank %d: %g units, busy %.3f s (%.3f ms a unit; CPU %.3f ms a unit), setup "
                 "%.3f s, %.0f bytes sent\n",
                 r, w.units, w.busy_seconds, w.units > 0 ? 1e3 * w.busy_seconds / w.units : 0.0,
                 w.units > 0 ? 1e3 * w.cpu_seconds / w.units : 0.0, w.setup_seconds, w.bytes_sent);
  }
  const double helper_units = units - all[0].units;
  std::fprintf(stderr, "  rank 0 received %.0f bytes, %.0f bytes a unit\n", bytes,
               helper_units > 0 ? bytes / helper_units : 0.0);
  std::fprintf(stderr, "  rank 0 answered %g requests, %.1f us each\n", all[0].answered,
               all[0].answered > 0 ? 1e6 * all[0].answer_seconds / all[0].answered : 0.0);
}

void hand_out(const World& world, int count, const DoUnit& do_unit, const TakeResult& take,
              RankWork& work) {
  Dispatcher d(world, count, take);
  // Inside do_unit, answering the others: not this rank's own work.
  double answering = 0, answering_cpu = 0;
  const std::function<void()> answer = [&] {
    const auto start = std::chrono::steady_clock::now();
    const double cpu = thread_cpu_seconds();
    d.answer_waiting();
    answering += seconds_since(start);
    answering_cpu += thread_cpu_seconds() - cpu;
  };
  while (d.units_left() || d.helpers_asking()) {
    stop_if_interrupted();  // between its own units; the waits poll on their own
    const bool answered = d.answer_waiting();
    if (d.units_left()) {
      const int index = d.take_unit();
      const auto start = std::chrono::steady_clock::now();
      const double cpu = thread_cpu_seconds();
      answering = answering_cpu = 0;
      std::vector<unsigned char> result = do_unit(index, answer);
      work.busy_seconds += seconds_since(start) - answering;
      work.cpu_seconds += thread_cpu_seconds() - cpu - answering_cpu;
      ++work.units;
      take(index, result);
    } else if (!answered) {
      wait_for_message(MPI_ANY_SOURCE, kTagRequest);  // nothing left to do: the last results
    }
  }
  work.answered = d.answered();
  work.answer_seconds = d.answer_seconds();
}

void help(const World& world, const DoUnit& do_unit, const SharingOptions& options,
          RankWork& work) {
  const bool dies = world.rank == options.abort_rank;
  const std::function<void()> nothing = [] {};
  // The first requests are empty; each later one carries the result of a unit. Rank 0 answers
  // a rank's requests in the order they were sent (MPI keeps the order between two ranks),
  // and once it answers "no more work" it answers so to all that rank's open requests.
  const std::vector<unsigned char> first;
  for (int i = 0; i < kUnitsInFlight; ++i) send_bytes(first, 0, kTagRequest);
  for (int closed = 0; closed < kUnitsInFlight;) {
    const int index = receive_int(0, kTagWork);
    if (index < 0) {
      ++closed;
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    const double cpu = thread_cpu_seconds();
    const std::vector<unsigned char> result = do_unit(index, nothing);
    work.busy_seconds += seconds_since(start);
    work.cpu_seconds += thread_cpu_seconds() - cpu;
    ++work.units;
    if (dies) std::abort();
    const std::vector<unsigned char> request = request_with(index, result);
    work.bytes_sent += static_cast<double>(request.size());
    send_bytes(request, 0, kTagRequest);
  }
  if (dies) std::abort();
}

}  // namespace

void share_work(const World& world, int count, const DoUnit& do_unit, const TakeResult& take,
                const SharingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RankWork work;
  work.setup_seconds = options.setup_seconds;
  if (world.is_root()) {
    hand_out(world, count, do_unit, take, work);
  } else {
    help(world, do_unit, options, work);
  }
  barrier();
  report(world, work, seconds_since(start), options.report);
}

}  // namespace raystep::distributed
