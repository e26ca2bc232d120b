// cloud_reprojection's parameters (engine/src/clouds/cloud_reprojection.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(CloudReprojectionParams, BLOCK_PASS)
  // This frame's local frame (view_block.glsl) -> the previous frame's clip: where a point
  // seen now was in the previous image (the camera's motion and turn, any projection).
  SKY_MEMBER(mat4, previous_local_to_clip)
  SKY_MEMBER(vec4, previous_camera)  // xyz: the previous camera in this frame's local frame (m); w: its sun azimuth (rad, equirect)
  SKY_MEMBER(ivec4, block)           // xy: o; z: b; w: 1 when the history is valid
  SKY_MEMBER(vec4, motion)           // xy: q0 - q0_prev (m), the field's own motion; z: 1 if nothing moved; w: max n
SKY_END_BLOCK(CloudReprojectionParams, params)
