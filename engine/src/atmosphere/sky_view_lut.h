#pragma once
// sky_view_lut: per-view in-scattered radiance over all directions (shaders/atmosphere/sky_view_lut.comp).
// Needs the atmosphere and view blocks and the transmittance and multiple-scattering LUTs bound.
#include "atmosphere/lut_texture.h"
#include "gl/shader_cache.h"
#include "sky/scene.h"

namespace sky {
void runSkyViewLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, const gl::Defines& defines,
                   LutTexture& lut);
}  // namespace sky
