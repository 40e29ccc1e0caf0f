#include "core/interrupt.hpp"

namespace raystep {

namespace {
std::atomic<bool> g_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");
}  // namespace

bool request_interrupt() noexcept { return g_requested.exchange(true); }
bool interrupt_requested() noexcept { return g_requested.load(); }
const std::atomic<bool>* interrupt_flag() noexcept { return &g_requested; }

}  // namespace raystep
