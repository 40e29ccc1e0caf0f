#include "live/render_worker.hpp"

#include <exception>

#include "render/progressive.hpp"

namespace raystep::inspect {

RenderWorker::~RenderWorker() { stop(); }

void RenderWorker::stop() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
  running_ = false;
  cancel_ = false;
}

void RenderWorker::start(const LiveScene& live) {
  stop();
  const uint64_t render = ++renders_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    error_.clear();
  }
  running_ = true;
  thread_ = std::thread([this, &live, render] {
    try {
      const bool finished =
          render_progressive(live.scene(), live.accelerator(), live.options(), live.textures(),
                             cancel_, [&](const ProgressivePass& p) {
                               ShownPass shown{p.block, p.image, p.seconds, p.last, render};
                               std::lock_guard<std::mutex> lock(mutex_);
                               newest_ = std::move(shown);
                             });
      if (!finished) ++cancelled_;
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
    }
    running_ = false;
  });
}

std::optional<ShownPass> RenderWorker::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<ShownPass> out = std::move(newest_);
  newest_.reset();
  return out;
}

void RenderWorker::wait() {
  if (thread_.joinable()) thread_.join();
  running_ = false;
}

std::string RenderWorker::error() {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

}  // namespace raystep::inspect
