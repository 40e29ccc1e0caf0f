// The picking code: a click selects the ray drawn nearest it on the screen.
#include <gtest/gtest.h>

#include "drawing.hpp"

namespace raystep::inspect {
namespace {

TEST(InspectPicking, NearestSegmentWithinTolerance) {
  std::vector<OnScreen> items = {
      {NodeRef{0, 0}, false, 0, 0, 100, 0, 0.5},
      {NodeRef{0, 1}, false, 0, 10, 100, 10, 0.5},
  };
  EXPECT_EQ(pick_on_screen(items, 50, 2, 8), (NodeRef{0, 0}));
  EXPECT_EQ(pick_on_screen(items, 50, 7, 8), (NodeRef{0, 1}));
  EXPECT_FALSE(pick_on_screen(items, 50, 30, 8).has_value());
  EXPECT_FALSE(pick_on_screen(items, 120, 0, 8).has_value());
}

}  // namespace
}  // namespace raystep::inspect
