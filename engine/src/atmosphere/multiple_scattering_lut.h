#pragma once
// multiple_scattering_lut: Hillaire 2020's Psi(h, mu_s) (shaders/atmosphere/multiple_scattering_lut.comp).
// Needs the atmosphere block and the transmittance LUT bound.
#include "atmosphere/lut_texture.h"
#include "gl/shader_cache.h"
#include "sky/scene.h"

namespace sky {
void runMultipleScatteringLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, LutTexture& lut);
}  // namespace sky
