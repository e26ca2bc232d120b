#version 450 core
#extension GL_GOOGLE_include_directive : enable
// sky (vertex): the full-screen triangle, plus what is constant over the frame for the sun disc:
// the camera's transmittance to the top of the atmosphere at the cosines of the disc's upper and
// lower edge. The fragment pass interpolates ln T linearly in mu between them (ln T is smooth in
// mu across the 0.53 deg disc except where the disc touches the horizon, whose part below it
// shows the ground instead), so a sky pixel pays no transmittance fetch.
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/view.glsl"
#include "../contract/atmosphere_block.glsl"
#include "../model/lut_mapping.glsl"
#include "transmittance_lookup.glsl"

layout(location = 0) flat out vec3 sun_log_t_lower;
layout(location = 1) flat out vec3 sun_log_t_upper;
layout(location = 2) flat out vec2 sun_mu_edges;  // cosines of the lower and upper edge

void main() {
  const vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID >> 1) * 4 - 1);
  gl_Position = vec4(p, 0.0, 1.0);

  const float Rg = atmosphere.bottom_radius;
  const float r0 = min(Rg + view.camera_altitude, atmosphere.top_radius);
  const float mu_horizon = -sqrt(max(1.0 - (Rg / r0) * (Rg / r0), 0.0));
  const float theta_s = acos(clamp(view.sun_direction.z, -1.0, 1.0));
  const float alpha = atmosphere.sun_angular_radius;
  const float mu_lower = max(cos(min(theta_s + alpha, PI)), mu_horizon);
  const float mu_upper = max(cos(max(theta_s - alpha, 0.0)), mu_lower);
  sun_mu_edges = vec2(mu_lower, mu_upper);
  sun_log_t_lower = log(max(lookupTransmittanceToTop(r0, mu_lower), vec3(1e-30)));
  sun_log_t_upper = log(max(lookupTransmittanceToTop(r0, mu_upper), vec3(1e-30)));
}
