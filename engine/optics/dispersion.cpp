#include "optics/dispersion.hpp"

#include <cmath>

namespace raystep {

namespace {

double inverse_square_um(double wavelength_nm) {
  const double um = wavelength_nm / 1000.0;
  return 1.0 / (um * um);
}

// One lobe of the fit: a Gaussian with one width below its peak and another above it.
double lobe(double wavelength_nm, double peak, double width_below, double width_above) {
  const double s = wavelength_nm < peak ? width_below : width_above;
  const double t = (wavelength_nm - peak) / s;
  return std::exp(-0.5 * t * t);
}

std::array<WavelengthSample, kWavelengthCount> compute_samples() {
  constexpr double bin = (kVisibleMaxNm - kVisibleMinNm) / kWavelengthCount;
  constexpr double step = 1.0;  // nm, the integration step inside a bin
  const int steps = static_cast<int>(std::lround(bin / step));
  std::array<WavelengthSample, kWavelengthCount> samples{};
  Color total(0.0);
  for (int k = 0; k < kWavelengthCount; ++k) {
    const double lo = kVisibleMinNm + k * bin;
    Vec3 xyz(0.0);
    for (int s = 0; s < steps; ++s) xyz += cie_1931_xyz(lo + (s + 0.5) * step) * step;
    const Color rgb = glm::max(xyz_to_linear_srgb(xyz), Color(0.0));
    samples[k] = {lo + 0.5 * bin, rgb};
    total += rgb;
  }
  for (auto& s : samples) s.weight /= total;
  return samples;
}

}  // namespace

double Dispersion::index_at(double wavelength_nm) const {
  return a + b * inverse_square_um(wavelength_nm);
}

Dispersion no_dispersion(double n_d) { return Dispersion{n_d, 0.0}; }

Dispersion dispersion_from_cauchy_b(double n_d, double b_um2) {
  return Dispersion{n_d - b_um2 * inverse_square_um(kFraunhoferD), b_um2};
}

Dispersion dispersion_from_abbe(double n_d, double abbe) {
  const double spread = inverse_square_um(kFraunhoferF) - inverse_square_um(kFraunhoferC);
  return dispersion_from_cauchy_b(n_d, (n_d - 1.0) / (abbe * spread));
}

Vec3 cie_1931_xyz(double nm) {
  // Wyman, Sloan and Shirley (2013), equation 2: weights, peaks and the two widths, in nm.
  const double x = 1.056 * lobe(nm, 599.8, 37.9, 31.0) + 0.362 * lobe(nm, 442.0, 16.0, 26.7) -
                   0.065 * lobe(nm, 501.1, 20.4, 26.2);
  const double y = 0.821 * lobe(nm, 568.8, 46.9, 40.5) + 0.286 * lobe(nm, 530.9, 16.3, 31.1);
  const double z = 1.217 * lobe(nm, 437.0, 11.8, 36.0) + 0.681 * lobe(nm, 459.0, 26.0, 13.8);
  return {x, y, z};
}

Color xyz_to_linear_srgb(const Vec3& v) {
  // IEC 61966-2-1 (sRGB), D65 white, rows R, G, B.
  return {3.2406 * v.x - 1.5372 * v.y - 0.4986 * v.z, -0.9689 * v.x + 1.8758 * v.y + 0.0415 * v.z,
          0.0557 * v.x - 0.2040 * v.y + 1.0570 * v.z};
}

const std::array<WavelengthSample, kWavelengthCount>& wavelength_samples() {
  static const std::array<WavelengthSample, kWavelengthCount> samples = compute_samples();
  return samples;
}

}  // namespace raystep
