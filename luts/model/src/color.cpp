#include "sky/model/color.h"

#include <stdexcept>

#include "sky/model/spectral_tables.h"

namespace sky::model {

namespace {
constexpr double kMaxLuminousEfficacy = 683.0;  // lm W^-1 at 555 nm
}

Xyz spectralRadianceToXyz(const std::vector<double>& wavelengths_nm,
                          const std::vector<double>& radiance) {
  if (wavelengths_nm.size() != radiance.size())
    throw std::invalid_argument("spectralRadianceToXyz: one radiance per wavelength");
  const auto xb = interpolateSpectrum(tabulatedSpectrum("cie1931", "xbar"), wavelengths_nm, "--wavelengths");
  const auto yb = interpolateSpectrum(tabulatedSpectrum("cie1931", "ybar"), wavelengths_nm, "--wavelengths");
  const auto zb = interpolateSpectrum(tabulatedSpectrum("cie1931", "zbar"), wavelengths_nm, "--wavelengths");
  Xyz out;
  if (wavelengths_nm.size() < 2) return out;  // an integral needs an interval
  // Trapezoid rule: integral f dl ~ sum_i (f_i + f_{i+1}) / 2 (l_{i+1} - l_i).
  for (size_t i = 0; i + 1 < wavelengths_nm.size(); ++i) {
    const double dl = wavelengths_nm[i + 1] - wavelengths_nm[i];
    if (!(dl > 0)) throw std::invalid_argument("--wavelengths must be strictly increasing for colour");
    out.x += 0.5 * dl * (radiance[i] * xb[i] + radiance[i + 1] * xb[i + 1]);
    out.y += 0.5 * dl * (radiance[i] * yb[i] + radiance[i + 1] * yb[i + 1]);
    out.z += 0.5 * dl * (radiance[i] * zb[i] + radiance[i + 1] * zb[i + 1]);
  }
  out.x *= kMaxLuminousEfficacy;
  out.y *= kMaxLuminousEfficacy;
  out.z *= kMaxLuminousEfficacy;
  return out;
}

double luminance(const std::vector<double>& wavelengths_nm, const std::vector<double>& radiance) {
  return spectralRadianceToXyz(wavelengths_nm, radiance).y;
}

std::array<double, 3> xyzToLinearSrgb(const Xyz& c) {
  return {3.2404542 * c.x - 1.5371385 * c.y - 0.4985314 * c.z,
          -0.9692660 * c.x + 1.8760108 * c.y + 0.0415560 * c.z,
          0.0556434 * c.x - 0.2040259 * c.y + 1.0572252 * c.z};
}

}  // namespace sky::model
