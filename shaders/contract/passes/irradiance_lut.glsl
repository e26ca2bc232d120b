// irradiance_lut's parameters (engine/src/atmosphere/irradiance_lut.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(IrradianceLutParams, BLOCK_PASS)
  SKY_MEMBER(int, ray_steps)        // march steps per direction
  SKY_MEMBER(int, sqrt_directions)  // sqrt of the direction count
SKY_END_BLOCK(IrradianceLutParams, params)
