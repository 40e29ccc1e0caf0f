#include "progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

#include "core/whole_number.hpp"

namespace raystep::cli {

namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

// "[#####.....]" with `inside` characters between the brackets.
std::string bar(double fraction, int inside) {
  const int filled = std::clamp(static_cast<int>(fraction * inside), 0, inside);
  return "[" + std::string(filled, '#') + std::string(inside - filled, '.') + "]";
}

constexpr int kWidestBar = 30, kNarrowestBar = 10;
constexpr auto kRedrawEvery = std::chrono::milliseconds(250);

}  // namespace

std::string progress_line(const ProgressState& s, int columns) {
  const double fraction =
      s.rows_total > 0 ? std::clamp(double(s.rows_done) / s.rows_total, 0.0, 1.0) : 1.0;
  const double left = fraction > 0 ? s.elapsed * (1.0 - fraction) / fraction : 0.0;
  const double rate = s.elapsed > 0 ? double(s.rays) / s.elapsed / 1e6 : 0.0;
  const std::string percent = format("%3.0f%%", std::floor(fraction * 100));
  const std::string rows =
      "rows " + std::to_string(s.rows_done) + "/" + std::to_string(s.rows_total);
  const std::string mrays = format("%.2f Mrays/s", rate);
  const std::string times = format("%.1f s elapsed, %.1f s left", s.elapsed, left);
  const std::string time_left = format("%.1f s left", left);
  const size_t room = columns > 1 ? size_t(columns - 1) : 0;

  // The fields after the bar, fullest first; the first whose line fits, with a bar as wide as
  // the room allows (at most 30), wins.
  const std::vector<std::vector<std::string>> tails = {{percent, rows, mrays, times},
                                                       {percent, mrays, times},
                                                       {percent, mrays, time_left},
                                                       {percent, time_left}};
  for (const auto& tail : tails) {
    std::string text = " " + tail.front();  // the percentage, right after the bar
    for (size_t i = 1; i < tail.size(); ++i) text += "  " + tail[i];
    const size_t brackets = 2;
    if (text.size() + brackets + kNarrowestBar > room) continue;
    const int inside =
        static_cast<int>(std::min<size_t>(kWidestBar, room - text.size() - brackets));
    return bar(fraction, inside) + text;
  }
  // No room for a bar: the numbers alone, then the percentage alone, then nothing.
  for (const std::string& text : {percent + "  " + time_left, percent}) {
    if (text.size() <= room) return text;
  }
  return "";
}

int terminal_columns() {
  winsize size{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  if (const char* columns = std::getenv("COLUMNS")) {
    const std::optional<int64_t> n = parse_whole_number(columns);
    if (n && *n > 0 && *n <= 10000) return static_cast<int>(*n);
  }
  return 80;
}

ProgressBar::ProgressBar(bool enabled)
    : enabled_(enabled && ::isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(int rows_done, int rows_total, uint64_t rays) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0 || now - last_draw_ < kRedrawEvery) return;
  last_draw_ = now;
  const int columns = terminal_columns();
  std::string line = progress_line({rows_done, rows_total, rays, elapsed}, columns);
  // Spaces over what is left of a longer line drawn before (within the terminal's width now).
  const size_t length = line.size();
  const size_t room = size_t(std::max(0, columns - 1));
  if (length < std::min(drawn_, room)) line += std::string(std::min(drawn_, room) - length, ' ');
  std::fprintf(stderr, "\r%s", line.c_str());
  std::fflush(stderr);
  drawn_ = length;
}

void ProgressBar::finish() {
  if (drawn_ == 0) return;
  const size_t room = size_t(std::max(0, terminal_columns() - 1));
  std::fprintf(stderr, "\r%s\r", std::string(std::min(drawn_, room), ' ').c_str());
  std::fflush(stderr);
  drawn_ = 0;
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
