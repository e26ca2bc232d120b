#pragma once
// multiple_scattering_lut: the multiple-scattering LUT of the planned model: Hillaire 2020's
// isotropic Psi(h, mu_s) (shaders/atmosphere/multiple_scattering_lut.comp) or, with
// SKY_MS_DIRECTIONAL=1, the directional model (shaders/atmosphere/directional_ms_lut.comp).
// Needs the atmosphere block and the transmittance LUT bound.
#include "atmosphere/lut_texture.h"
#include "gl/shader_cache.h"
#include "sky/scene.h"

namespace sky {

// The LUT and, for the directional model, the two per-order arrays it iterates with.
struct MultipleScatteringLuts {
  LutTexture total;             // what later passes sample
  LutTexture order_a, order_b;  // directional: L_{n-1} and L_n, ping-pong
};

void runMultipleScatteringLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, const gl::Defines& defines,
                              MultipleScatteringLuts& luts);

}  // namespace sky
