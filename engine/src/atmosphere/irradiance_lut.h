#pragma once
// irradiance_lut: sky irradiance on a horizontal plane E(h, mu_s) (shaders/atmosphere/irradiance_lut.comp),
// for the ground and for an engine's ambient light. Needs the atmosphere block and the
// transmittance and multiple-scattering LUTs bound.
#include "atmosphere/lut_texture.h"
#include "gl/shader_cache.h"
#include "sky/scene.h"

namespace sky {
void runIrradianceLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, const gl::Defines& defines,
                      LutTexture& lut);
}  // namespace sky
