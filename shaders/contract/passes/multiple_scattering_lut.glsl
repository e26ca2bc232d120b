// multiple_scattering_lut's parameters, both models (engine/src/atmosphere/multiple_scattering_lut.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(MultipleScatteringLutParams, BLOCK_PASS)
  SKY_MEMBER(int, ray_steps)        // march steps per ray
  SKY_MEMBER(int, sqrt_directions)  // hillaire: sqrt of the direction count; directional: azimuths
  SKY_MEMBER(int, order)            // directional: the order this dispatch computes
SKY_END_BLOCK(MultipleScatteringLutParams, params)
