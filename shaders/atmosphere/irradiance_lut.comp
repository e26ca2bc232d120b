#version 450 core
#extension GL_GOOGLE_include_directive : enable
// irradiance_lut: sky irradiance on a horizontal plane, E(h, mu_s) = int_{mu > 0} L_sky(w) mu dw
// per unit... in W m^-2 nm^-1 (solar irradiance included), with L_sky from marchScattering (all
// orders: single + the multiple-scattering LUT), over sqrt_directions^2 directions (below). The
// direct sun is not included (the ground
// shader adds E_sun T_sun mu_s). The texels hold ln E (below).
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/ray_sphere.glsl"
#include "../contract/atmosphere_block.glsl"
#include "medium.glsl"
#include "phase.glsl"
#include "../model/lut_mapping.glsl"
#include "../model/sh_basis.glsl"
#include "sh_source.glsl"
#include "transmittance_lookup.glsl"
#include "multiple_scattering_lookup.glsl"
#include "scattering_march.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform writeonly image2D irradiance_lut;
#include "../contract/passes/irradiance_lut.glsl"

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(irradiance_lut);
  if (texel.x >= size.x || texel.y >= size.y) return;
  const float Rg = atmosphere.bottom_radius, Rt = atmosphere.top_radius;
  const vec2 h_mu_s = irradianceHMuSFromUv(Rg, Rt, (vec2(texel) + 0.5) / vec2(size), vec2(size));
  const float h = h_mu_s.x, mu_s = h_mu_s.y;
  const vec3 o = vec3(0.0, 0.0, Rg + h);
  const vec3 s = vec3(sqrt(max(1.0 - mu_s * mu_s, 0.0)), 0.0, mu_s);
  // Directions: mu = u^2 with u at n midpoints (dense at the horizon: in twilight the sky is
  // brightest just above it, towards the sun, where cosine-weighted directions put none below
  // 12 deg elevation and the ground came out 10-20% dark), n azimuths on [0, pi] (the field is
  // symmetric about the sun's vertical plane). E = int L mu dmu dphi = 4 int_0^1 int_0^pi L u^3 du dphi.
  const int n = params.sqrt_directions;
  vec3 sum = vec3(0.0);
  for (int i = 0; i < n * n; ++i) {
    const float u = (float(i / n) + 0.5) / float(n);
    const float phi = PI * (float(i % n) + 0.5) / float(n);
    const float mu = u * u;
    const float sin_t = sqrt(max(1.0 - mu * mu, 0.0));
    const vec3 d = vec3(sin_t * cos(phi), sin_t * sin(phi), mu);
    bool hits_ground;
    const float D = viewRayLength(Rg + h, h, mu, hits_ground);
    sum += (4.0 * u * u * u) * marchScattering(o, h, d, s, D, params.ray_steps, false).radiance;
  }
  const vec3 E = sum * PI / float(n * n);
  // Stored as ln E (floored at 1e-35): filtered bilinearly, E is interpolated geometrically,
  // exact for an exponential, and into the planet's shadow E falls by about e per degree of the
  // sun's depth (linear interpolation overestimated the twilight ground by up to 170%).
  imageStore(irradiance_lut, texel, vec4(log(max(E, vec3(1e-35))), 1.0));
}
