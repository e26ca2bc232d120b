// cloud_noise's and cloud_weather's parameters (engine/src/clouds/cloud_noise.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(CloudNoiseParams, BLOCK_PASS)
  SKY_MEMBER(uint, seed)  // clouds.seed
SKY_END_BLOCK(CloudNoiseParams, params)
