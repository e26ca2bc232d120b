#pragma once
// transmittance_lut: the compute pass that fills T(r, mu) (shaders/atmosphere/transmittance_lut.comp)
// into an RGBA32F texture (optical depth in 16F visibly bands, DESIGN.md section 4).
#include "atmosphere/lut_texture.h"
#include "gl/shader_cache.h"

namespace sky {

struct TransmittanceLutQuality {
  int width = 256, height = 64;  // mu x r texels
  int segments = 2;              // Gauss-Legendre segments per smooth piece of a ray (8 nodes each)
  bool operator==(const TransmittanceLutQuality&) const = default;
};

// Needs the atmosphere block bound. Writes `lut`, then from it `sun_lut`: the transmittance to
// the sun averaged over its disc (shaders/atmosphere/sun_transmittance_lut.comp), at the same size.
void runTransmittanceLut(gl::ShaderCache& shaders, const TransmittanceLutQuality& q, LutTexture& lut,
                         LutTexture& sun_lut);

}  // namespace sky
