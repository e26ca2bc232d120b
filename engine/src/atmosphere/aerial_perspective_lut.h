#pragma once
// aerial_perspective_lut: froxel in-scattering and transmittance in front of opaque geometry and
// clouds (shaders/atmosphere/aerial_perspective_lut.comp), rebuilt every frame (it follows the
// view). Reads the atmosphere and view blocks and the transmittance and multiple-scattering LUTs.
#include "gl/handles.h"

namespace sky {

struct AerialPerspectiveLut {
  gl::Texture inscatter, transmittance;  // 3D RGBA32F, size^3
  int size = 0;
};

struct PassContext;
void runAerialPerspectiveLut(PassContext& ctx);

}  // namespace sky
