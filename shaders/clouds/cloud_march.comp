#version 450 core
#extension GL_GOOGLE_include_directive : enable
// cloud_march (compute): the same march as cloud_march.frag (cloud_march.glsl), one invocation
// per cloud-target pixel at its centre (texel + 0.5, as gl_FragCoord).
#include "../common/constants.glsl"
#include "../common/bindings.glsl"
#include "../common/ray_sphere.glsl"
#include "../common/view.glsl"
#include "../atmosphere/atmosphere_params.glsl"
#include "model/lut_mapping.glsl"
#include "../atmosphere/transmittance_lookup.glsl"
#include "cloud_params.glsl"
#include "cloud_density.glsl"
#include "cloud_phase.glsl"
#include "cloud_shell.glsl"
#include "cloud_march.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba32f) uniform writeonly image2D cloud_layer;
layout(binding = 1, r32f) uniform writeonly image2D cloud_distance;

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, cloud_target_size))) return;
  const CloudSample c = marchCloudPixel(vec2(texel) + 0.5);
  imageStore(cloud_layer, texel, vec4(c.radiance, c.transmittance));
  imageStore(cloud_distance, texel, vec4(c.distance));
}
