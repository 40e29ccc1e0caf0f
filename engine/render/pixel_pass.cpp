#include "render/pixel_pass.hpp"

#include <tbb/blocked_range2d.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

namespace raystep {

int render_threads(const RenderOptions& options) {
  return options.threads > 0 ? options.threads
                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

namespace {

bool bad_value(const Color& c) {
  return !std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || c.r < 0 || c.g < 0 ||
         c.b < 0;
}

// The grid points of `grid` a pass traces.
int64_t points_to_trace(int grid_width, int grid_height, bool skip_coarser) {
  const int64_t all = int64_t(grid_width) * grid_height;
  if (!skip_coarser) return all;
  return all - int64_t((grid_width + 1) / 2) * ((grid_height + 1) / 2);
}

}  // namespace

PixelPassResult trace_pixel_pass(const Tracer& tracer, int threads, const PixelGrid& grid,
                                 Image& image, const RenderControl& control) {
  const int width = image.width(), height = image.height();
  const int step = std::max(1, grid.step);
  const int grid_width = (width + step - 1) / step, grid_height = (height + step - 1) / step;
  const int64_t total = points_to_trace(grid_width, grid_height, grid.skip_coarser);
  tbb::task_arena arena(threads);
  tbb::combinable<RayCounts> counts;
  std::atomic<int> rows_done{0};
  std::atomic<int64_t> pixels_done{0};
  std::atomic<uint64_t> rays_done{0};
  std::atomic<bool> skipped{false};
  std::mutex report_mutex;
  PixelPassResult result;
  constexpr int kTile = 16;

  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, grid_height, kTile, 0, grid_width, kTile),
        [&](const tbb::blocked_range2d<int>& r) {
          if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
            skipped.store(true, std::memory_order_relaxed);
            return;
          }
          RayCounts& local = counts.local();
          const uint64_t rays_before = local.total();
          int64_t traced = 0;
          for (int gy = r.rows().begin(); gy < r.rows().end(); ++gy) {
            for (int gx = r.cols().begin(); gx < r.cols().end(); ++gx) {
              if (grid.skip_coarser && gx % 2 == 0 && gy % 2 == 0) continue;
              const int x = gx * step, y = gy * step;
              const Color c = tracer.pixel(x, y, local);
              ++traced;
              if (bad_value(c)) {
                std::lock_guard lock(report_mutex);
                result.bad_pixels.emplace_back(x, y);
              }
              if (!grid.paint_blocks) {
                image.set(x, y, c);
                continue;
              }
              for (int yy = y; yy < std::min(y + step, height); ++yy)
                for (int xx = x; xx < std::min(x + step, width); ++xx) image.set(xx, yy, c);
            }
          }
          const uint64_t rays = rays_done += local.total() - rays_before;
          const int64_t done = pixels_done += traced;
          if (control.progress && total > 0) {
            const int rows = static_cast<int>(done * height / total);
            std::unique_lock lock(report_mutex, std::try_to_lock);
            if (lock.owns_lock() && rows > rows_done.load()) {
              rows_done = rows;
              control.progress(rows, height, rays);
            }
          }
        },
        tbb::simple_partitioner());
  });

  result.counts = counts.combine([](RayCounts a, const RayCounts& b) { return a += b; });
  result.traced = pixels_done.load();
  result.complete = !skipped.load();
  return result;
}

}  // namespace raystep
