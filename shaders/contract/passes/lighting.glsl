// The lighting queries' parameters (engine/src/lighting/lighting_query.cpp): one point of the
// last frame's local frame (view_block.glsl) per dispatch.
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(LightingParams, BLOCK_PASS)
  SKY_MEMBER(vec4, position)     // xyz: the point in the local frame (m); w: its altitude (m)
  SKY_MEMBER(vec4, world_x)      // xyz: the world's axes in the local frame (the SH are the world's)
  SKY_MEMBER(vec4, world_y)
  SKY_MEMBER(vec4, world_z)
  SKY_MEMBER(int, march_steps)   // per direction (ambient)
  SKY_MEMBER(int, clouds)        // 1: the cloud block holds a cloud layer
SKY_END_BLOCK(LightingParams, params)
