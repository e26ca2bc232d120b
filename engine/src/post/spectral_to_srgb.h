#pragma once
// Conversion of the three channel samples of spectral radiance (680, 550, 440 nm) to linear
// sRGB whose Y is luminance (cd m^-2): the spectrum is taken as the piecewise-linear
// interpolation of the three samples (constant beyond them) over 360-830 nm, then
// XYZ = 683 int L(lambda) {xbar, ybar, zbar} dlambda with the CIE 1931 2-degree functions, and
// sRGB = M_XYZ->sRGB XYZ (IEC 61966-2-1, D65). Linear in the samples, hence a 3x3 matrix.
namespace sky {

struct SpectralToSrgb {
  double m[3][3];  // m[row][col]: row = sRGB r,g,b; col = channel (680, 550, 440 nm)
};

SpectralToSrgb channelSpectralToSrgb();

}  // namespace sky
