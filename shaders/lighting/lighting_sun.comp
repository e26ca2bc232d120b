#version 450 core
#extension GL_GOOGLE_include_directive : enable
// lighting_sun: what the sun gives a point, for the host's directional light: the atmosphere's
// transmittance towards the sun's disc (lookupSunTransmittance, as the sky pass lights its
// ground) and the clouds', T_cloud = exp(-tau) (cloud_ground_shadow.glsl: the shadow map where it
// covers the point, else the light march). Writes (T_atm, T_cloud) to texel (0, 0).
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/ray_sphere.glsl"
#include "../common/view.glsl"
#include "../contract/atmosphere_block.glsl"
#include "../model/lut_mapping.glsl"
#include "../atmosphere/transmittance_lookup.glsl"
#include "../contract/cloud_block.glsl"
#include "../clouds/cloud_density.glsl"
#include "../clouds/cloud_phase.glsl"
#include "../clouds/cloud_shell.glsl"
#include "../clouds/cloud_march.glsl"
#include "../clouds/cloud_ground_shadow.glsl"
#include "../contract/passes/lighting.glsl"

layout(local_size_x = 1) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform writeonly image2D lighting_result;

void main() {
  const float R = atmosphere.bottom_radius;
  const vec3 p = params.position.xyz;
  const float h = params.position.w;
  const vec3 up = normalize(p + vec3(0.0, 0.0, R));
  const vec3 s = view.sun_direction.xyz;
  const float mu_s = dot(up, s);
  const vec3 T_atm = lookupSunTransmittance(R + h, mu_s);
  const float T_cloud = params.clouds != 0 && mu_s > -0.2 ? cloudSunTransmittance(p, h, s) : 1.0;
  imageStore(lighting_result, ivec2(0, 0), vec4(T_atm, T_cloud));
}
