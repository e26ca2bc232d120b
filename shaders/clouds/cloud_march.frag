#version 450 core
#extension GL_GOOGLE_include_directive : enable
// cloud_march (fragment): one cloud-target pixel per fragment, the march of cloud_march.glsl.
// Out 0: (L_c, T_c); out 1: the transmittance-weighted cloud distance (m).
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

layout(location = 0) out vec4 out_cloud;
layout(location = 1) out float out_distance;

void main() {
  const CloudSample c = marchCloudPixel(gl_FragCoord.xy);
  out_cloud = vec4(c.radiance, c.transmittance);
  out_distance = c.distance;
}
