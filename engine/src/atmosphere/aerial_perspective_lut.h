#pragma once
// aerial_perspective_lut: froxel in-scattering and transmittance in front of opaque geometry
// (shaders/atmosphere/aerial_perspective_lut.comp), rebuilt per view. Needs the atmosphere and
// view blocks and the transmittance and multiple-scattering LUTs bound.
#include "gl/handles.h"
#include "gl/shader_cache.h"
#include "sky/scene.h"

namespace sky {

struct AerialPerspectiveLut {
  gl::Texture inscatter, transmittance;  // 3D RGBA32F, size^3
  int size = 0;
};

void runAerialPerspectiveLut(gl::ShaderCache& shaders, const AtmosphereQuality& q, const gl::Defines& defines,
                             AerialPerspectiveLut& lut);

}  // namespace sky
