// Dispersion (optics/dispersion.hpp): Cauchy's law anchored at n_d, the Abbe number, and the
// spectral samples whose CIE weights keep white light white.
#include "optics/dispersion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace raystep {
namespace {

TEST(dispersion, both_constructions_give_n_d_at_the_d_line) {
  for (const double n_d : {1.33, 1.5, 1.7, 2.4}) {
    EXPECT_NEAR(dispersion_from_cauchy_b(n_d, 0.0042).index_at(kFraunhoferD), n_d, 1e-14);
    EXPECT_NEAR(dispersion_from_cauchy_b(n_d, 0.0).index_at(kFraunhoferD), n_d, 0.0);
    for (const double v : {20.0, 36.4, 64.2}) {
      EXPECT_NEAR(dispersion_from_abbe(n_d, v).index_at(kFraunhoferD), n_d, 1e-14);
    }
  }
}

TEST(dispersion, an_abbe_number_gives_back_its_f_minus_c_spread) {
  // V_d = (n_d - 1) / (n_F - n_C): BK7 (1.5168, 64.17) and a dense flint (1.72, 29.5).
  for (const auto [n_d, v] : {std::pair{1.5168, 64.17}, std::pair{1.72, 29.5}}) {
    const Dispersion d = dispersion_from_abbe(n_d, v);
    const double spread = d.index_at(kFraunhoferF) - d.index_at(kFraunhoferC);
    EXPECT_NEAR(spread, (n_d - 1.0) / v, 1e-14);
    EXPECT_NEAR((d.index_at(kFraunhoferD) - 1.0) / spread, v, 1e-9);
    EXPECT_TRUE(d.dispersive());
    EXPECT_GT(d.b, 0.0);
    // Blue bends more than red: the index falls with the wavelength.
    EXPECT_GT(d.index_at(400.0), d.index_at(700.0));
  }
  // BK7's catalogue Cauchy B is about 0.0042 um^2; the Abbe number implies nearly that.
  EXPECT_NEAR(dispersion_from_abbe(1.5168, 64.17).b, 0.0042, 0.0002);
}

TEST(dispersion, cauchy_b_is_the_coefficient_of_one_over_lambda_squared) {
  const Dispersion d = dispersion_from_cauchy_b(1.5, 0.01);
  EXPECT_DOUBLE_EQ(d.b, 0.01);
  // At 500 nm = 0.5 um, B / lambda^2 = 0.04; at 1000 nm it is 0.01.
  EXPECT_NEAR(d.index_at(500.0) - d.index_at(1000.0), 0.03, 1e-14);
  EXPECT_NEAR(d.index_at(500.0), d.a + 0.04, 1e-14);
}

TEST(dispersion, no_dispersion_is_the_same_index_at_every_wavelength) {
  for (const Dispersion d :
       {no_dispersion(1.5), dispersion_from_cauchy_b(1.5, 0.0), dispersion_from_abbe(1.0, 30.0)}) {
    EXPECT_FALSE(d.dispersive());
    const double n = d.index_at(kFraunhoferD);
    for (double nm = 380.0; nm <= 780.0; nm += 7.5) EXPECT_EQ(d.index_at(nm), n) << nm;
    for (const auto& s : wavelength_samples()) EXPECT_EQ(d.index_at(s.nm), n) << s.nm;
  }
  EXPECT_EQ(no_dispersion(1.5).index_at(450.0), 1.5);  // bit for bit the plain index
  EXPECT_EQ(Dispersion{}.index_at(550.0), 1.0);        // the default is the vacuum
}

TEST(dispersion, samples_are_the_centres_of_equal_bins_over_the_visible_range) {
  const auto& samples = wavelength_samples();
  ASSERT_EQ(samples.size(), size_t{kWavelengthCount});
  const double bin = (kVisibleMaxNm - kVisibleMinNm) / kWavelengthCount;
  for (int k = 0; k < kWavelengthCount; ++k) {
    EXPECT_DOUBLE_EQ(samples[k].nm, kVisibleMinNm + (k + 0.5) * bin);
  }
  EXPECT_EQ(&samples, &wavelength_samples());  // computed once
}

TEST(dispersion, weights_are_non_negative_and_each_channel_sums_to_one) {
  Color sum(0.0);
  for (const auto& s : wavelength_samples()) {
    for (int c = 0; c < 3; ++c) EXPECT_GE(s.weight[c], 0.0) << s.nm << " channel " << c;
    sum += s.weight;
  }
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], 1.0, 1e-12) << "channel " << c;
  // So a split whose every ray returns the same colour adds up to that colour.
  const Color grey(0.37), tint(0.9, 0.5, 0.2);
  Color grey_sum(0.0), tint_sum(0.0);
  for (const auto& s : wavelength_samples()) {
    grey_sum += s.weight * grey;
    tint_sum += s.weight * tint;
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(grey_sum[c], grey[c], 1e-12);
    EXPECT_NEAR(tint_sum[c], tint[c], 1e-12);
  }
}

TEST(dispersion, red_lies_at_longer_wavelengths_than_green_and_green_than_blue) {
  Color mean(0.0);
  for (const auto& s : wavelength_samples()) mean += s.weight * s.nm;  // weights sum to 1
  EXPECT_GT(mean.r, mean.g);
  EXPECT_GT(mean.g, mean.b);
  // Roughly where the sRGB primaries' light comes from.
  EXPECT_GT(mean.r, 590.0);
  EXPECT_NEAR(mean.g, 545.0, 25.0);
  EXPECT_LT(mean.b, 480.0);
  // The shortest bin is blue's, the longest red's, and green peaks in the middle.
  const auto& samples = wavelength_samples();
  EXPECT_GT(samples.front().weight.b, samples.front().weight.r);
  EXPECT_GT(samples.back().weight.r, samples.back().weight.g);
  EXPECT_EQ(samples.back().weight.b, 0.0);  // clamped: the far red is outside blue's gamut
}

TEST(dispersion, the_fit_follows_the_cie_1931_table) {
  // CIE 1931 2-degree tabulated values; the multi-lobe fit is within a few per cent of them.
  EXPECT_NEAR(cie_1931_xyz(555.0).y, 1.0000, 0.01);
  EXPECT_NEAR(cie_1931_xyz(600.0).x, 1.0622, 0.02);
  EXPECT_NEAR(cie_1931_xyz(450.0).z, 1.7471, 0.05);
  EXPECT_NEAR(cie_1931_xyz(500.0).y, 0.3230, 0.02);
  // The area under ybar (the table sums to 106.857 in 1 nm steps from 360 to 830 nm).
  double area = 0.0;
  for (double nm = 360.5; nm < 830.0; nm += 1.0) area += cie_1931_xyz(nm).y;
  EXPECT_NEAR(area, 106.857, 1.0);
  // The matrix takes D65's XYZ (0.95047, 1, 1.08883) to sRGB white.
  const Color white = xyz_to_linear_srgb({0.95047, 1.0, 1.08883});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(white[c], 1.0, 1e-3);
}

}  // namespace
}  // namespace raystep
