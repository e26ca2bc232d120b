// The sky pass's parameters (engine/src/atmosphere/sky_pass.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(SkyParams, BLOCK_PASS)
  SKY_MEMBER(int, march_steps)            // SKY_PER_PIXEL_MARCH: steps per pixel
  SKY_MEMBER(int, draw_sun_disc)          // 1: the sun's disc
  SKY_MEMBER(float, aerial_max_distance)  // m, the froxels' last slice
SKY_END_BLOCK(SkyParams, params)
