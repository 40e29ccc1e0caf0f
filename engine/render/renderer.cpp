#include "render/renderer.hpp"

#include <tbb/blocked_range2d.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "accel/factory.hpp"

namespace raystep {

AccelKind resolve_accel(const RenderOptions& o) {
  if (o.accel != AccelKind::automatic) return o.accel;
  switch (o.stage) {
    case Stage::primary:
    case Stage::frames:
      return AccelKind::brute;  // lessons 1-2 test every triangle
    case Stage::hierarchies:
      return AccelKind::spheres;
    default:
      return AccelKind::bvh;
  }
}

std::unique_ptr<Accelerator> make_accelerator(const Scene& scene, const RenderOptions& o) {
  const TriangleTest test = Tracer::triangle_test_for(o.stage);
  return build_accelerator(resolve_accel(o), scene, test, o.sphere_tree_nearest_first, o.threads);
}

Image render_image(const Scene& scene, const Accelerator& accel, const RenderOptions& options,
                   const TextureSampler& textures, RenderStats* stats,
                   const RenderControl& control) {
  const int width = scene.camera.width, height = scene.camera.height;
  Image image(width, height);
  const Tracer tracer(scene, accel, options, textures);
  const auto start = std::chrono::steady_clock::now();

  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  tbb::task_arena arena(threads);
  tbb::combinable<RayCounts> counts;
  std::atomic<int> rows_done{0};  // counted in tile rows' worth of pixels
  std::atomic<int64_t> pixels_done{0};
  std::atomic<uint64_t> rays_done{0};
  std::mutex report_mutex;
  std::vector<std::pair<int, int>> bad;
  constexpr int kTile = 16;

  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, height, kTile, 0, width, kTile),
        [&](const tbb::blocked_range2d<int>& r) {
          if (control.cancel && control.cancel->load(std::memory_order_relaxed)) return;
          RayCounts& local = counts.local();
          const uint64_t rays_before = local.total();
          for (int y = r.rows().begin(); y < r.rows().end(); ++y) {
            for (int x = r.cols().begin(); x < r.cols().end(); ++x) {
              const Color c = tracer.pixel(x, y, local);
              if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || c.r < 0 ||
                  c.g < 0 || c.b < 0) {
                std::lock_guard lock(report_mutex);
                bad.emplace_back(x, y);
              }
              image.set(x, y, c);
            }
          }
          const uint64_t rays = rays_done += local.total() - rays_before;
          const int64_t done = pixels_done += int64_t(r.rows().size()) * r.cols().size();
          if (control.progress) {
            const int rows = static_cast<int>(done / width);
            std::unique_lock lock(report_mutex, std::try_to_lock);
            if (lock.owns_lock() && rows > rows_done.load()) {
              rows_done = rows;
              control.progress(rows, height, rays);
            }
          }
        },
        tbb::simple_partitioner());
  });

  if (stats) {
    stats->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->counts = counts.combine([](RayCounts a, const RayCounts& b) { return a += b; });
    std::sort(bad.begin(), bad.end());
    stats->bad_pixels = std::move(bad);
    stats->cancelled = control.cancel && control.cancel->load();
  }
  return image;
}

}  // namespace raystep
