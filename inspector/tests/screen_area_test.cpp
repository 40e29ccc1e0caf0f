// The part of the window the overlays leave free (inspector/screen_area.cpp), on rectangles
// whose answer can be worked out by hand.
#include "screen_area.hpp"

#include <gtest/gtest.h>

namespace raystep::inspect {
namespace {

TEST(InspectScreenArea, NothingCoveredLeavesTheWholeWindow) {
  const ScreenRect r = largest_free_rect({0, 0, 960, 600}, {});
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.y0, 0);
  EXPECT_EQ(r.x1, 960);
  EXPECT_EQ(r.y1, 600);
}

TEST(InspectScreenArea, FourCornersLeaveTheLargestRectangleBetweenThem) {
  // A panel top left 400x200, a status top right 200x50, a legend and an image at the bottom.
  const std::vector<ScreenRect> covered = {
      {0, 0, 400, 200}, {760, 0, 960, 50}, {0, 450, 200, 600}, {680, 420, 960, 600}};
  const ScreenRect r = largest_free_rect({0, 0, 960, 600}, covered);
  // Candidates by hand: 960 x (420-200) = 211200; (680-200) x (600-200) = 192000;
  // (760-400) x 420 = 151200; (680-400) x 600 = 168000. The first is the largest.
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.y0, 200);
  EXPECT_EQ(r.x1, 960);
  EXPECT_EQ(r.y1, 420);
  for (const ScreenRect& c : covered) EXPECT_FALSE(r.overlaps(c));
  // For a square drawing the taller one shows it larger: 400 high against 220.
  const ScreenRect square = largest_free_rect({0, 0, 960, 600}, covered, 1.0);
  EXPECT_EQ(square.x0, 200);
  EXPECT_EQ(square.y0, 200);
  EXPECT_EQ(square.x1, 680);
  EXPECT_EQ(square.y1, 600);
}

}  // namespace
}  // namespace raystep::inspect
