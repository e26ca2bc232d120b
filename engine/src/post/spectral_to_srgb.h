#pragma once
// Conversion of the three channel samples of spectral radiance (680, 550, 440 nm) to linear
// sRGB whose Y is luminance (cd m^-2): XYZ = M L with the 3x3 matrix M fitted by least squares
// to the CPU reference's sky spectra at 48 wavelengths converted through CIE 1931
// (sky/model/channel_colour.h: fittedChannelToXyz(), from luts/data/sky_colour_reference.csv),
// then sRGB = M_XYZ->sRGB XYZ (IEC 61966-2-1, D65). Its error against the full spectrum and that
// of the piecewise-linear reconstruction it replaced: docs/atmosphere.md, section "Colour".
namespace sky {

struct SpectralToSrgb {
  double m[3][3];  // m[row][col]: row = sRGB r,g,b; col = channel (680, 550, 440 nm)
};

SpectralToSrgb channelSpectralToSrgb();

}  // namespace sky
