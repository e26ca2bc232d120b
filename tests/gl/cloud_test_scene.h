#pragma once
// Small cloud scenes for the cloud GL tests: tiny images and few steps (llvmpipe is slow; the
// noise volumes take seconds to build, so each test binary shares one renderer per suite).
#include <algorithm>
#include <cmath>
#include <string>

#include "sky/image.h"
#include "sky/scene.h"

namespace sky::test {

// Cumulus over a camera on the ground looking towards the sun's side at a low sun.
inline Scene smallCloudScene(int width = 40, int height = 22) {
  Scene s;
  s.width = width;
  s.height = height;
  s.sun.zenith_deg = 70;
  s.sun.azimuth_deg = 0;
  s.camera.altitude_m = 200;
  s.camera.heading_deg = 40;
  s.camera.pitch_deg = 25;
  s.camera.fov_deg = 80;
  s.clouds.enabled = true;
  s.clouds.coverage = 0.4;  // broken cumulus: sunlit edges and gaps (0.5 and above is mostly overcast)
  s.clouds.quality.steps = 32;
  s.clouds.quality.light_steps = 4;
  return s;
}

// What every cloud image must be: finite, non-negative radiance, T_c in [0, 1].
struct CloudImageStats {
  bool finite = true, non_negative = true, transmittance_in_range = true;
  float min_transmittance = 1, max_radiance = 0;
  int cloudy_pixels = 0;  // T_c < 0.99
};

inline CloudImageStats cloudImageStats(const Image& layer) {
  CloudImageStats st;
  for (int y = 0; y < layer.height; ++y) {
    for (int x = 0; x < layer.width; ++x) {
      for (int c = 0; c < 4; ++c) {
        const float v = layer.at(x, y, c);
        if (!std::isfinite(v)) st.finite = false;
        if (v < 0) st.non_negative = false;
        if (c < 3) st.max_radiance = std::max(st.max_radiance, v);
      }
      const float T = layer.at(x, y, 3);
      if (T < 0 || T > 1) st.transmittance_in_range = false;
      st.min_transmittance = std::min(st.min_transmittance, T);
      if (T < 0.99f) ++st.cloudy_pixels;
    }
  }
  return st;
}

inline bool finiteNonNegative(const Image& img) {
  return std::all_of(img.pixels.begin(), img.pixels.end(), [](float v) { return std::isfinite(v) && v >= 0; });
}

}  // namespace sky::test
