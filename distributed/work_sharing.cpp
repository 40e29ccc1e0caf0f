#include "work_sharing.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace raystep::distributed {

namespace {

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
      : count_(count), take_(take), helpers_asking_(world.size - 1) {}

  bool units_left() const { return next_ < count_; }
  int take_unit() { return next_++; }
  bool helpers_asking() const { return helpers_asking_ > 0; }

  // Answers every request waiting now: takes its result, sends the next unit or "no more
  // work" (-1). Returns whether there was any.
  bool answer_waiting() {
    bool any = false;
    MPI_Status status;
    while (message_waiting(MPI_ANY_SOURCE, kTagRequest, status)) {
      any = true;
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
      if (next < 0) --helpers_asking_;
      send_int(next, status.MPI_SOURCE, kTagWork);
    }
    return any;
  }

 private:
  int count_;
  const TakeResult& take_;
  int next_ = 0;
  int helpers_asking_;
};

void hand_out(const World& world, int count, const DoUnit& do_unit, const TakeResult& take) {
  Dispatcher d(world, count, take);
  const std::function<void()> answer = [&] { d.answer_waiting(); };
  while (d.units_left() || d.helpers_asking()) {
    const bool answered = d.answer_waiting();
    if (d.units_left()) {
      const int index = d.take_unit();
      take(index, do_unit(index, answer));
    } else if (!answered) {
      wait_for_message(MPI_ANY_SOURCE, kTagRequest);  // nothing left to do: the last results
    }
  }
}

void help(const World& world, const DoUnit& do_unit, const SharingOptions& options) {
  const bool dies = world.rank == options.abort_rank;
  const std::function<void()> nothing = [] {};
  std::vector<unsigned char> request;  // empty: the first
  for (;;) {
    send_bytes(request, 0, kTagRequest);
    const int index = receive_int(0, kTagWork);
    if (index < 0) break;
    const std::vector<unsigned char> result = do_unit(index, nothing);
    if (dies) std::abort();
    request = request_with(index, result);
  }
  if (dies) std::abort();
}

}  // namespace

void share_work(const World& world, int count, const DoUnit& do_unit, const TakeResult& take,
                const SharingOptions& options) {
  if (world.is_root()) {
    hand_out(world, count, do_unit, take);
  } else {
    help(world, do_unit, options);
  }
  barrier();
}

}  // namespace raystep::distributed
