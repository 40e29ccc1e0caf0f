#pragma once
// The progress bar on stderr: shown only when stderr is a terminal, not with --quiet, and only
// once a render has run for a second (short renders stay silent). It fits the terminal's
// width, redraws at most four times a second, and erases exactly what it drew.
#include <chrono>
#include <cstdint>
#include <string>

#include "render/tracer.hpp"

namespace raystep::cli {

// What the bar shows, at one moment of a render.
struct ProgressState {
  int rows_done = 0, rows_total = 0;  // pixels done, counted in rows' worth
  uint64_t rays = 0;                  // rays traced so far, all threads
  double elapsed = 0.0;               // seconds since the render started
};

// The bar's line for a terminal `columns` wide, at most columns - 1 characters (a character in
// the last column makes some terminals wrap). With room it reads
//   [######........................]  20%  rows 97/480  0.25 Mrays/s  1.0 s elapsed, 4.0 s left
// and as the terminal narrows it shortens the bar (down to 10 characters), then drops, in this
// order, the rows, the elapsed time, the rate and the bar, and last keeps only the percentage.
std::string progress_line(const ProgressState& state, int columns);

// The width of the terminal on stderr: its own (TIOCGWINSZ), else $COLUMNS, else 80.
int terminal_columns();

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled);
  void update(int rows_done, int rows_total, uint64_t rays_so_far);
  void finish();  // erases the bar's line

 private:
  bool enabled_;
  size_t drawn_ = 0;  // the length of the line on screen now (0: none)
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

// "rendered 320x240 in 0.41 s with bvh: 76800 primary, 0 reflected, 0 refracted, 0 shadow rays,
// 0.19 Mrays/s"
std::string render_summary(int width, int height, double seconds, const RayCounts& counts,
                           const std::string& accel);

}  // namespace raystep::cli
