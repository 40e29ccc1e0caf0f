// The sRGB curve (core/transfer_curve.hpp) against the numbers of IEC 61966-2-1.
#include "core/transfer_curve.hpp"

#include <gtest/gtest.h>

namespace raystep {
namespace {

TEST(transfer_curve, known_values) {
  EXPECT_DOUBLE_EQ(srgb_encode(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgb_encode(1.0), 1.0);  // 1.055 - 0.055, within a rounding of 1
  // Half the light is shown by code 0.735 (188 of 255), not 0.5: why linear files look dark.
  EXPECT_NEAR(srgb_encode(0.5), 0.735357, 1e-6);
  // 18 % grey, the photographer's middle grey, is code 0.461 (118 of 255).
  EXPECT_NEAR(srgb_encode(0.18), 0.461356, 1e-6);
  // On the straight part near black the slope is 12.92.
  EXPECT_DOUBLE_EQ(srgb_encode(0.001), 0.01292);
}

TEST(transfer_curve, decode_undoes_encode) {
  for (int i = 0; i <= 1000; ++i) {
    const double light = i / 1000.0;
    EXPECT_NEAR(srgb_decode(srgb_encode(light)), light, 1e-12) << light;
  }
}

TEST(transfer_curve, is_continuous_and_increasing_at_the_knee) {
  const double knee = 0.0031308;
  // The standard's constants are rounded, which leaves a step of 3e-8 at the knee: far below
  // one code of a 16-bit file (1.5e-5), so no file can show it.
  EXPECT_NEAR(srgb_encode(knee - 1e-12), srgb_encode(knee + 1e-12), 1e-7);
  EXPECT_NEAR(srgb_decode(0.04045 - 1e-12), srgb_decode(0.04045 + 1e-12), 1e-7);
  double last = -1.0;
  for (int i = 0; i <= 10000; ++i) {
    const double code = srgb_encode(i / 10000.0);
    EXPECT_GT(code, last);
    last = code;
  }
}

TEST(transfer_curve, clamps_outside_the_unit_range) {
  EXPECT_EQ(srgb_encode(-0.5), 0.0);
  EXPECT_DOUBLE_EQ(srgb_encode(7.0), 1.0);
  EXPECT_DOUBLE_EQ(srgb_decode(1.5), 1.0);
}

}  // namespace
}  // namespace raystep
