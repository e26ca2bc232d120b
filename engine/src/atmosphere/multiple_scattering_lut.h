#pragma once
// multiple_scattering_lut: the multiple-scattering LUT of the planned model: Hillaire 2020's
// isotropic Psi(h, mu_s) (shaders/atmosphere/multiple_scattering_lut.comp) or the directional
// model (shaders/atmosphere/directional_ms_lut.comp, its orders above the last explicit one by
// directional_ms_tail.comp). Reads the atmosphere block and the transmittance LUT.
#include "atmosphere/lut_texture.h"

namespace sky {

// The LUT and, for the directional model, the two per-order arrays it iterates with.
struct MultipleScatteringLuts {
  LutTexture total;             // what later passes sample
  LutTexture order_a, order_b;  // directional: L_{n-1} and L_n, ping-pong
};

struct PassContext;
void runMultipleScatteringLut(PassContext& ctx);

}  // namespace sky
