// aerial_perspective_lut's parameters (engine/src/atmosphere/aerial_perspective_lut.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(AerialPerspectiveLutParams, BLOCK_PASS)
  SKY_MEMBER(float, max_distance)   // m, the last slice
  SKY_MEMBER(int, steps_per_slice)  // march steps per froxel slice
SKY_END_BLOCK(AerialPerspectiveLutParams, params)
