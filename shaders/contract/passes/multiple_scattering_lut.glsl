// multiple_scattering_lut's parameters, both models (engine/src/atmosphere/multiple_scattering_lut.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(MultipleScatteringLutParams, BLOCK_PASS)
  SKY_MEMBER(int, ray_steps)        // march steps per ray
  SKY_MEMBER(int, sqrt_directions)  // hillaire: sqrt of the direction count; directional: azimuths
  SKY_MEMBER(int, order)            // directional: the order this dispatch computes
  SKY_MEMBER(int, mie_modes)        // directional: azimuthal modes of the Mie table, 0 = no table
  SKY_MEMBER(int, lut_rows)         // directional: the LUT's altitude rows (the Mie kernel pass)
SKY_END_BLOCK(MultipleScatteringLutParams, params)
