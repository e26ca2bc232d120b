#pragma once
// Spectral mode colour conversion (DESIGN.md section 5): spectral radiance -> CIE 1931 2-degree
// XYZ -> linear sRGB, and luminance in cd m^-2 = 683 lm/W * integral L(lambda) ybar(lambda) dlambda.
#include <array>
#include <vector>

namespace sky::model {

struct Xyz {
  double x = 0, y = 0, z = 0;  // X, Y, Z with the 683 lm/W factor included (Y = luminance)
};

// Trapezoidal integration over the given (increasing) wavelengths of L * cmf, cmf linearly
// interpolated from the 5 nm CIE table; wavelengths must lie in 360..830 nm.
Xyz spectralRadianceToXyz(const std::vector<double>& wavelengths_nm,
                          const std::vector<double>& radiance);
double luminance(const std::vector<double>& wavelengths_nm, const std::vector<double>& radiance);
// IEC 61966-2-1 sRGB primaries, D65 white, linear (no transfer curve).
std::array<double, 3> xyzToLinearSrgb(const Xyz& xyz);

}  // namespace sky::model
