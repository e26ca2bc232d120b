#include "post/spectral_to_srgb.h"

#include "atmosphere/atmosphere_params.h"
#include <array>
#include <vector>

#include "sky/model/color.h"

namespace sky {
namespace {

// Weight of channel sample c in the piecewise-linear spectrum at wavelength l; the channel
// wavelengths are kChannelWavelengthsNm = (680, 550, 440), held constant beyond the ends.
double channelWeight(int c, double l) {
  const double w0 = kChannelWavelengthsNm[2], w1 = kChannelWavelengthsNm[1], w2 = kChannelWavelengthsNm[0];
  double blue = 0, green = 0, red = 0;
  if (l <= w0) blue = 1;
  else if (l <= w1) { const double a = (l - w0) / (w1 - w0); blue = 1 - a; green = a; }
  else if (l <= w2) { const double a = (l - w1) / (w2 - w1); green = 1 - a; red = a; }
  else red = 1;
  return c == 0 ? red : c == 1 ? green : blue;
}

}  // namespace

SpectralToSrgb channelSpectralToSrgb() {
  // Column c is the sRGB of the spectrum whose channel-c sample is 1 and the others 0 (the
  // conversion is linear in the samples); integrated on the CIE table's own 5 nm grid.
  std::vector<double> wl;
  for (double l = 360.0; l <= 830.0; l += 5.0) wl.push_back(l);
  SpectralToSrgb out{};
  for (int c = 0; c < 3; ++c) {
    std::vector<double> basis(wl.size());
    for (size_t i = 0; i < wl.size(); ++i) basis[i] = channelWeight(c, wl[i]);
    const std::array<double, 3> rgb = model::xyzToLinearSrgb(model::spectralRadianceToXyz(wl, basis));
    for (int r = 0; r < 3; ++r) out.m[r][c] = rgb[static_cast<size_t>(r)];
  }
  return out;
}

}  // namespace sky
