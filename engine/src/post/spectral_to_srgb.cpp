#include "post/spectral_to_srgb.h"

#include <array>
#include <numbers>

#include "sky/model/channel_colour.h"

namespace sky {

SpectralToSrgb channelSpectralToSrgb(double sun_zenith_rad, double camera_altitude_m) {
  // Column c is the sRGB of the channel vector e_c (the conversion is linear in the samples).
  const model::ChannelMatrix xyz =
      model::channelMatrixAt(model::engineChannelToXyz(), sun_zenith_rad * 180.0 / std::numbers::pi, camera_altitude_m);
  SpectralToSrgb out{};
  for (int c = 0; c < 3; ++c) {
    const std::array<double, 3> rgb =
        model::xyzToLinearSrgb({xyz.m[0][c], xyz.m[1][c], xyz.m[2][c]});
    for (int r = 0; r < 3; ++r) out.m[r][c] = rgb[static_cast<size_t>(r)];
  }
  return out;
}

}  // namespace sky
