// What one frame's cloud march samples (engine/src/clouds/cloud_sampling.h): its own binding,
// since every pass that includes cloud_march.glsl has it beside its own parameters.
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(CloudSamplingParams, BLOCK_CLOUD_SAMPLING)
  SKY_MEMBER(ivec4, target)  // xy: pixels of the cloud (march) target
  SKY_MEMBER(ivec4, block)   // xy: pixel o of each block this frame; zw: full-resolution cloud target size
  SKY_MEMBER(vec4, jitter)   // x: fract(1/2 + k phi); y: 1 jittered, 0 step midpoints
SKY_END_BLOCK(CloudSamplingParams, sampling)
