#pragma once
// A request to stop, made by a signal handler (Ctrl-C, SIGTERM, ...) and polled by the engine's
// long waits that have no render loop of their own to cancel, such as the mesh importer's
// sandbox. The command line sets it; the engine only reads it.
#include <atomic>

namespace raystep {

// Async-signal-safe: only stores to a lock-free atomic. Returns whether a request had already
// been made (a second Ctrl-C exits at once).
bool request_interrupt() noexcept;
bool interrupt_requested() noexcept;
// The flag itself, for loops that take a `const std::atomic<bool>*` (RenderControl::cancel).
const std::atomic<bool>* interrupt_flag() noexcept;

}  // namespace raystep
