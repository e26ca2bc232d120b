#pragma once
// Conversion of the three channel samples of spectral radiance (680, 550, 440 nm) to linear
// sRGB whose Y is luminance (cd m^-2): XYZ = M(sun zenith, camera altitude) L with the 3x3
// matrices fitted to CIEDE2000, one per sun angle and camera altitude, on the CPU reference's
// sky spectra at 48 wavelengths converted through CIE 1931 (sky/model/channel_colour.h:
// engineChannelToXyz(), from tests/data/sky_colour_reference.csv), bilinear in the sun zenith at
// the camera and the camera's altitude; then
// sRGB = M_XYZ->sRGB XYZ (IEC 61966-2-1, D65). Its error against the full spectrum and that of the
// conversions it replaced: docs/atmosphere.md, section "Colour".
namespace sky {

struct SpectralToSrgb {
  double m[3][3];  // m[row][col]: row = sRGB r,g,b; col = channel (680, 550, 440 nm)
};

SpectralToSrgb channelSpectralToSrgb(double sun_zenith_rad, double camera_altitude_m);

}  // namespace sky
