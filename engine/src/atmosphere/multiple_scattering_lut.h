#pragma once
// multiple_scattering_lut: the multiple-scattering LUT of the planned model: Hillaire 2020's
// isotropic Psi(h, mu_s) (shaders/atmosphere/multiple_scattering_lut.comp) or the directional
// model (shaders/atmosphere/directional_ms_lut.comp, its orders above the last explicit one by
// directional_ms_tail.comp; the Mie table's kernels by directional_ms_mie_kernel.comp). Reads the
// atmosphere block and the transmittance LUT.
#include "atmosphere/lut_texture.h"

namespace sky {

// The LUT and, for the directional model, the two per-order arrays it iterates with, and the
// Mie table (shaders/atmosphere/ms_directions.glsl) when the atmosphere has a forward-peaked
// component (AtmosphereBlock::mie_table_component >= 0).
struct MultipleScatteringLuts {
  LutTexture total;             // what later passes sample
  LutTexture order_a, order_b;  // directional: L_{n-1} and L_n, ping-pong
  LutTexture mie_total;                 // directional: ln J_M of all orders, what later passes sample
  LutTexture mie_order_a, mie_order_b;  // directional: ln J_M of orders n-1 and n, ping-pong
  LutTexture mie_kernel;        // directional: the azimuthal kernels (directional_ms_mie_kernel.comp)
};

struct PassContext;
void runMultipleScatteringLut(PassContext& ctx);

}  // namespace sky
