// sky_view_lut's parameters (engine/src/atmosphere/sky_view_lut.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(SkyViewLutParams, BLOCK_PASS)
  SKY_MEMBER(int, ray_steps)  // march steps per texel
SKY_END_BLOCK(SkyViewLutParams, params)
