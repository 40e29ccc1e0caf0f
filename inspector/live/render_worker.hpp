#pragma once
// The live window's renderer on a thread of its own (docs/live.md): each change starts a
// progressive render (render/progressive.hpp: 8x8 blocks first, then 4, 2 and every pixel) and
// cancels the one running. The window's timer takes the newest pass; VTK is never touched here.
//
// The rule that keeps it safe: the scene is changed only between stop() and start(), on the
// window's thread, so the worker reads a scene that nobody writes.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

#include "core/image.hpp"
#include "live/live_scene.hpp"

namespace raystep::inspect {

// One pass as the window shows it: a copy of the image, whose pixels are `block` wide.
struct ShownPass {
  int block = 0;
  Image image;
  double seconds = 0;
  bool last = false;
  uint64_t render = 0;  // which start() it belongs to
};

class RenderWorker {
 public:
  RenderWorker() = default;
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  // Cancels the render running, if any, and waits for its thread to end.
  void stop();
  // Renders `live` progressively (it must be prepared, and unchanged until the next stop()).
  void start(const LiveScene& live);
  // The newest pass not yet taken, if any.
  std::optional<ShownPass> take();
  // Waits until the running render has ended (its last pass given, or an error).
  void wait();
  bool running() const { return running_; }
  // How many renders a later start() or stop() cancelled before their last pass.
  int cancelled() const { return cancelled_; }
  // The message of the exception that ended the last render, if one did ("" otherwise).
  std::string error();

 private:
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
  std::mutex mutex_;
  std::optional<ShownPass> newest_;
  std::string error_;
  uint64_t renders_ = 0;
  std::atomic<int> cancelled_{0};
};

}  // namespace raystep::inspect
