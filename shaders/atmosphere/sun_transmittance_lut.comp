#version 450 core
#extension GL_GOOGLE_include_directive : enable
// sun_transmittance_lut: the transmittance towards the sun averaged over its disc,
//   <T>(r, mu_s) = 1/(pi alpha^2) int_disc T(r, mu'(y)) [mu' above the horizon] dA,
// with y a disc point's offset towards the zenith and mu'(y) = cos(theta_s - y) (the sideways
// offset changes mu' by < 1.1e-5 mu_s, dropped). With y = alpha sin(theta) the chord weight
// 2 sqrt(alpha^2 - y^2) dy / (pi alpha^2) becomes (2/pi) cos^2(theta) d(theta) on
// [-pi/2, pi/2]; the part below the horizon (theta < theta_lo) is cut off, and the rest is
// integrated by 2 x 8-point Gauss-Legendre (the reference's sun_disc.h does the same with 16
// points). T from the transmittance LUT, which this pass follows.
// RGBA32F: rgb = -ln <T> at (680, 550, 440) nm, a = mean cosine (below). Layout: luts/model/include/sky/model/lut_mapping.glsl
// (sunTransmittance*).
#include "../contract/bindings.glsl"
#include "../common/constants.glsl"
#include "../common/gauss_legendre.glsl"
#include "../contract/atmosphere_block.glsl"
#include "../model/lut_mapping.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform writeonly image2D sun_transmittance_lut;
layout(binding = UNIT_TRANSMITTANCE) uniform sampler2D transmittance_lut;

vec3 transmittanceToTop(float r, float mu) {
  const vec2 uv = transmittanceUvFromRMu(atmosphere.bottom_radius, atmosphere.top_radius, r, mu,
                                         vec2(textureSize(transmittance_lut, 0)));
  return exp(-textureLod(transmittance_lut, uv, 0.0).rgb);  // it holds the optical depth
}

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(sun_transmittance_lut);
  if (texel.x >= size.x || texel.y >= size.y) return;
  const float Rg = atmosphere.bottom_radius, alpha = atmosphere.sun_angular_radius;
  const vec2 r_mu_s = sunTransmittanceRMuSFromUv(Rg, atmosphere.top_radius, alpha, (vec2(texel) + 0.5) / vec2(size),
                                                 vec2(size));
  const float r = r_mu_s.x, mu_s = r_mu_s.y;
  const float sin_h = Rg / r;
  const float cos_h = -sqrt(max(1.0 - sin_h * sin_h, 0.0));  // the horizon's (zenith angle theta_h)
  const float sin_s = sqrt(max(1.0 - mu_s * mu_s, 0.0));
  // Disc points with theta_s - y > theta_h are hidden: y < y_lo = theta_s - theta_h, i.e.
  // theta < theta_lo. sin(y_lo) = sin_s cos_h - mu_s sin_h, without acos: float acos/asin of
  // cosines near the horizon err by ~1e-4 rad on llvmpipe, 2% of the disc.
  const float y_lo = asin(clamp(sin_s * cos_h - mu_s * sin_h, -1.0, 1.0));
  const float theta_lo = asin(clamp(y_lo / alpha, -1.0, 1.0));
  vec3 sum = vec3(0.0);
  float sum_cos = 0.0;  // <T max(mu', 0)> at 550 nm
  if (theta_lo < 0.5 * PI) {
    const float half_span = 0.25 * (0.5 * PI - theta_lo);  // two halves of [theta_lo, pi/2]
    for (int k = 0; k < 16; ++k) {
      const int half_index = k / 8, j = k % 8;
      const float x = j < 4 ? -GL8_NODE[3 - j] : GL8_NODE[j - 4];
      const float w = j < 4 ? GL8_WEIGHT[3 - j] : GL8_WEIGHT[j - 4];
      const float theta = theta_lo + half_span * (2.0 * float(half_index) + 1.0 + x);
      const float c = cos(theta);
      const float y = alpha * sin(theta);
      const float mu_c = max(mu_s * cos(y) + sin_s * sin(y), cos_h);  // cos(theta_s - y)
      const vec3 T = half_span * w * (2.0 / PI) * c * c * transmittanceToTop(r, mu_c);
      sum += T;
      sum_cos += T.g * max(mu_c, 0.0);
    }
  }
  // Stored as -ln <T> (0 visible: 80, e^-80 ~ 2e-35): linear interpolation of it is exact for an
  // exponential, where <T> falls by orders of magnitude within a few texels of the setting edge
  // (interpolating <T> itself overestimated it there by up to 7% at 440 nm).
  // a: the disc's mean cosine on a horizontal plane, <T max(mu', 0)> / <T> (at 550 nm, for all
  // three channels), so the direct irradiance E_sun <T max(mu', 0)> is <T> a. It differs from
  // max(mu_s, 0) while the disc sets: at the ground with the sun's centre on the horizon the
  // upper half still shines (the ground's direct light there was missing, 10% of its radiance).
  const float a = sum.g > 0.0 ? sum_cos / sum.g : 0.0;
  imageStore(sun_transmittance_lut, texel, vec4(min(-log(max(sum, vec3(1e-35))), vec3(80.0)), a));
}
