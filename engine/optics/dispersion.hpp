#pragma once
// Going further than lesson 4: dispersion, the coursework's wish for wavelength-dependent optics.
// Glass bends blue light more than red, because its refraction index falls with the wavelength.
// That is why a prism fans white light out into a spectrum, and why a lens has coloured edges.
//
// The index.  Cauchy's law (1836) is the simplest fit of a transparent material's index in the
// visible range:
//     n(lambda) = A + B / lambda^2,          lambda in micrometres, B in um^2.
// Glass catalogues give instead the index n_d at the Fraunhofer d line (587.56 nm, helium
// yellow) and the Abbe number
//     V_d = (n_d - 1) / (n_F - n_C),         F = 486.13 nm (hydrogen blue), C = 656.27 nm (red),
// large for weak dispersion (crown glass ~60), small for strong (dense flint ~20-30). Both
// constructions below keep the object's refraction_index as n_d, so that a dispersive object
// has the index it always had at 587.56 nm:
//     from B:    A = n_d - B / lambda_d^2;
//     from V_d:  n_F - n_C = B (1/lambda_F^2 - 1/lambda_C^2), so
//                B = (n_d - 1) / (V_d (1/lambda_F^2 - 1/lambda_C^2)), then A as above.
// With B = 0 the index is A = n_d at every wavelength, bit for bit.
//
// The wavelengths.  A dispersive refraction cannot send one ray: each wavelength bends its own
// way. It sends kWavelengthCount rays instead, one per equal bin of 400-700 nm, each at its
// bin's centre. Ray k's RGB result is multiplied, channel by channel, by the weight of its bin,
// and the products are added:
//     colour = sum_k weight_k * colour_k.
// The weights are the bins' share of the CIE 1931 2-degree colour-matching functions
// xbar, ybar, zbar, in linear sRGB:
//     XYZ_k   = integral over bin k of (xbar, ybar, zbar)(lambda) d lambda   (1 nm steps);
//     RGB_k   = M XYZ_k, M the XYZ -> linear sRGB (D65) matrix of IEC 61966-2-1;
//     negative components (the spectrum lies outside the sRGB gamut) clamped to 0;
//     weight_k = RGB_k / sum_j RGB_j, channel by channel.
// So every channel's weights add up to exactly 1: if all the rays return the same colour
// (no dispersion, or a grey background), the sum is that colour, and white light stays white.
// The colour-matching functions are not tabulated here: they are the analytic multi-lobe
// fit of Wyman, Sloan and Shirley, "Simple Analytic Approximations to the CIE XYZ Color
// Matching Functions", JCGT 2(2), 2013, equation 2, a sum of piecewise Gaussians
//     g(lambda; mu, s1, s2) = exp(-(lambda - mu)^2 / (2 s^2)),  s = s1 below mu, s2 above.
#include <array>

#include "core/color.hpp"

namespace raystep {

// The Fraunhofer lines that define n_d and the Abbe number, in nanometres.
constexpr double kFraunhoferD = 587.56;
constexpr double kFraunhoferF = 486.13;
constexpr double kFraunhoferC = 656.27;

// Cauchy's law for one object's interior. The default is the vacuum: n = 1 everywhere.
struct Dispersion {
  double a = 1.0;  // A, the index far in the infrared
  double b = 0.0;  // B, in um^2; 0: no dispersion
  // n(lambda) = A + B / lambda^2, lambda given in nanometres (converted to micrometres).
  double index_at(double wavelength_nm) const;
  bool dispersive() const { return b != 0.0; }
};

// No dispersion: n_d at every wavelength (A = n_d, B = 0).
Dispersion no_dispersion(double n_d);
// From Cauchy's B (um^2), anchored so that index_at(kFraunhoferD) == n_d.
Dispersion dispersion_from_cauchy_b(double n_d, double b_um2);
// From an Abbe number V_d > 0, anchored the same way; n_F - n_C = (n_d - 1) / V_d.
Dispersion dispersion_from_abbe(double n_d, double abbe);

// The spectral samples of a dispersive refraction: kWavelengthCount equal bins over
// [kVisibleMinNm, kVisibleMaxNm], each at its centre (412.5, 437.5, ..., 687.5 nm).
constexpr int kWavelengthCount = 12;
constexpr double kVisibleMinNm = 400.0;
constexpr double kVisibleMaxNm = 700.0;

struct WavelengthSample {
  double nm = 0.0;    // the wavelength the ray is refracted with
  Color weight{0.0};  // its share of each channel; each channel sums to 1 over the samples
};

// Computed once, on the first call (thread-safe), in increasing wavelength.
const std::array<WavelengthSample, kWavelengthCount>& wavelength_samples();

// The parts, for the tests and for anyone who wants to see the curves.
// CIE 1931 (xbar, ybar, zbar) at one wavelength, by the multi-lobe fit above.
Vec3 cie_1931_xyz(double wavelength_nm);
// XYZ to linear sRGB (D65), unclamped.
Color xyz_to_linear_srgb(const Vec3& xyz);

}  // namespace raystep
