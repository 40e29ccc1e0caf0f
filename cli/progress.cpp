#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace raystep::cli {

ProgressBar::ProgressBar(bool enabled)
    : enabled_(enabled && ::isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(int rows_done, int rows_total, uint64_t rays) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < 1.0) return;
  const double fraction = rows_total > 0 ? double(rows_done) / rows_total : 1.0;
  const int width = 30, filled = static_cast<int>(fraction * width);
  const double left = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::string bar(filled, '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "\r[%s] %3d%%  rows %d/%d  %.2f Mrays/s  %.1f s elapsed, %.1f s left ",
               bar.c_str(), static_cast<int>(fraction * 100), rows_done, rows_total,
               rays / elapsed / 1e6, elapsed, left);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(stderr, "\r%80s\r", "");
}

std::string render_summary(int width, int height, double seconds, const RayCounts& c,
                           const std::string& accel) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "rendered %dx%d in %.2f s with %s: %llu primary, %llu reflected, %llu refracted, "
                "%llu shadow rays, %.2f Mrays/s",
                width, height, seconds, accel.c_str(), (unsigned long long)c.by_kind[0],
                (unsigned long long)c.by_kind[1], (unsigned long long)c.by_kind[2],
                (unsigned long long)c.by_kind[3], seconds > 0 ? c.total() / seconds / 1e6 : 0.0);
  return buffer;
}

}  // namespace raystep::cli
