// The progress bar's line (cli/progress.hpp) fits the terminal it is drawn in: an 80-column
// terminal got a 93-character line, which wrapped and left a new line behind on every update.
#include "cli/progress.hpp"

#include <gtest/gtest.h>

namespace raystep::cli {
namespace {

const ProgressState kFifth{97, 480, 250000, 1.0};

TEST(progress_line, shows_every_field_when_there_is_room) {
  EXPECT_EQ(progress_line(kFifth, 120),
            "[######........................]  20%  rows 97/480  0.25 Mrays/s  1.0 s elapsed, "
            "3.9 s left");
}

TEST(progress_line, every_line_fits_its_width) {
  const std::vector<ProgressState> states = {
      {0, 480, 0, 1.0},
      kFifth,
      {480, 480, 123456789, 12.5},
      {16383, 16384, 99999999999ull, 99999.0},
      {0, 0, 0, 0.0},
  };
  for (const auto& s : states) {
    for (int columns = 0; columns <= 200; ++columns) {
      const std::string line = progress_line(s, columns);
      // One column is kept free: a character in the last one makes some terminals wrap.
      EXPECT_LT(line.size(), size_t(std::max(columns, 1))) << columns << ": " << line;
    }
  }
}

TEST(progress_line, narrows_by_shortening_the_bar_then_dropping_fields) {
  // 80 columns: everything, on a shorter bar.
  const std::string eighty = progress_line(kFifth, 80);
  EXPECT_EQ(eighty.size(), 79u) << eighty;
  EXPECT_NE(eighty.find("rows 97/480"), std::string::npos) << eighty;
  EXPECT_NE(eighty.find("1.0 s elapsed, 3.9 s left"), std::string::npos) << eighty;
  // Narrower: the rows go first, then the elapsed time, then the rate; the bar stays.
  const std::string sixty = progress_line(kFifth, 60);
  EXPECT_EQ(sixty.find("rows"), std::string::npos) << sixty;
  EXPECT_NE(sixty.find("elapsed"), std::string::npos) << sixty;
  const std::string narrow = progress_line(kFifth, 45);
  EXPECT_EQ(narrow.find("elapsed"), std::string::npos) << narrow;
  EXPECT_NE(narrow.find("Mrays/s"), std::string::npos) << narrow;
  EXPECT_NE(narrow.find("3.9 s left"), std::string::npos) << narrow;
  EXPECT_EQ(narrow.front(), '[') << narrow;
  // Very narrow: the percentage and the time left without a bar, then the percentage alone.
  EXPECT_EQ(progress_line(kFifth, 20), " 20%  3.9 s left");
  EXPECT_EQ(progress_line(kFifth, 8), " 20%");
  EXPECT_EQ(progress_line(kFifth, 4), "");
}

TEST(progress_line, the_bar_fills_with_the_fraction_done) {
  EXPECT_EQ(progress_line({0, 10, 0, 2.0}, 120).substr(0, 32), "[" + std::string(30, '.') + "]");
  EXPECT_EQ(progress_line({10, 10, 0, 2.0}, 120).substr(0, 37),
            "[" + std::string(30, '#') + "] 100%");
}

}  // namespace
}  // namespace raystep::cli
