#version 450 core
#extension GL_GOOGLE_include_directive : enable
// transmittance_lut: T(r, mu) to the top of the atmosphere for rays that do not hit the ground,
// in Bruneton's (r, mu) mapping (lut_mapping.glsl) with texel centres at the domain ends.
// RGBA32F: rgb = optical depth tau at (680, 550, 440) nm (T = exp(-tau); transmittance_lookup.glsl
// interpolates tau, which follows grazing rays far better than T), a = unused (1).
#include "../contract/bindings.glsl"
#include "../common/constants.glsl"
#include "../common/gauss_legendre.glsl"
#include "../contract/atmosphere_block.glsl"
#include "medium.glsl"
#include "optical_depth.glsl"
#include "../model/lut_mapping.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform writeonly image2D transmittance_lut;
#include "../contract/passes/transmittance_lut.glsl"

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(transmittance_lut);
  if (texel.x >= size.x || texel.y >= size.y) return;
  const vec2 uv = (vec2(texel) + 0.5) / vec2(size);
  const float Rg = atmosphere.bottom_radius, Rt = atmosphere.top_radius;
  const vec2 r_mu = transmittanceRMuFromUv(Rg, Rt, uv, vec2(size));
  const float r = r_mu.x, mu = r_mu.y;
  // The altitude straight from the mapping (rho), not r - Rg, keeps the ground row exact.
  const float rho = sqrt(max((Rt - Rg) * (Rt + Rg), 0.0)) * unitFromTexelCoord(uv.y, float(size.y));
  const float h = rho * rho / (r + Rg);
  const float d = lutDistanceToTop(Rt, r, mu);
  imageStore(transmittance_lut, texel, vec4(opticalDepth(r, h, mu, d, params.segments), 1.0));
}
