#pragma once
// transmittance_lut, CPU bake: T(r, mu) to the top at the texel centres of the GPU LUT
// (lut_mapping.h), by the reference's exact quadrature (transmittance.h).
#include <vector>

#include "atmosphere.h"

namespace sky::ref {

struct LutImage {
  int width = 0, height = 0, channels = 0;
  std::vector<double> values;  // row-major from texel row 0 (v = 0.5 / height), channels interleaved
  double at(int x, int y, int c) const {
    return values[(static_cast<size_t>(y) * width + x) * channels + c];
  }
};

// One channel per wavelength of `atm` (the GPU's order when baked at 680, 550, 440 nm).
LutImage bakeTransmittanceLut(const Atmosphere& atm, int width, int height);

}  // namespace sky::ref
