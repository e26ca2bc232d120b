// The tone-mapping pass's inputs (engine/src/post/tonemap.cpp).
#include "prelude.glsl"
#include "bindings.glsl"

SKY_BLOCK(PostBlock, BLOCK_POST)
  SKY_MEMBER(mat3, spectral_to_srgb)  // channel samples -> linear sRGB, Y in cd m^-2
  SKY_MEMBER(float, exposure)         // 1 / (1.2 2^EV100)
SKY_END_BLOCK(PostBlock, post)
