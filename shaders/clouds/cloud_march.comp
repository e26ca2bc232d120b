#version 450 core
#extension GL_GOOGLE_include_directive : enable
// cloud_march (compute): the same march as cloud_march.frag (cloud_march.glsl), one invocation
// per cloud-target pixel at its centre (texel + 0.5, as gl_FragCoord).
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/ray_sphere.glsl"
#include "../common/view.glsl"
#include "../contract/atmosphere_block.glsl"
#include "../model/lut_mapping.glsl"
#include "../atmosphere/transmittance_lookup.glsl"
#include "../contract/cloud_block.glsl"
#include "cloud_density.glsl"
#include "cloud_phase.glsl"
#include "cloud_shell.glsl"
#include "cloud_march.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform writeonly image2D cloud_layer;
layout(binding = IMAGE_OUT_1, r32f) uniform writeonly image2D cloud_distance;

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, sampling.target.xy))) return;
  const CloudSample c = marchCloudPixel(vec2(texel) + 0.5);
  imageStore(cloud_layer, texel, vec4(c.radiance, c.transmittance));
  imageStore(cloud_distance, texel, vec4(c.distance));
}
