#version 450 core
#extension GL_GOOGLE_include_directive : enable
// multiple_scattering_lut (Hillaire 2020, section 5.2): for a point at altitude h lit by a sun
// at mu_s with unit irradiance, the isotropic multiple-scattering source per unit sigma_s,
//   Psi(h, mu_s) = L2 / (1 - f_ms),
//   L2   = 1/(4 pi) int_sphere L1'(x, w) dw   (single scattering along w, isotropic phase, + ground)
//   f_ms = 1/(4 pi) int_sphere int_0^d T(x, x_t) sigma_s(x_t) dt dw  (transfer of isotropic light)
// The series 1/(1 - f_ms) is summed as (1 - f^K)/(1 - f) with K = 64 orders: equal to it for the
// Earth (f_ms <= 0.4), bounded (<= 64 L2) where a dense medium drives f_ms to 1.
// Directions: 8 x 8 stratified over the sphere (uniform in cos theta and phi); 20 steps per ray.
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/ray_sphere.glsl"
#include "../contract/atmosphere_block.glsl"
#include "medium.glsl"
#include "../model/lut_mapping.glsl"
#include "transmittance_lookup.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform writeonly image2D multiple_scattering_lut;
#include "../contract/passes/multiple_scattering_lut.glsl"

const int SERIES_ORDERS = 64;

vec3 sigmaSAt(float h) {
  vec3 s = vec3(0.0);
  for (int i = 0; i < MAX_COMPONENTS; ++i) {
    if (i < atmosphere.component_count) s += componentDensity(atmosphere.components[i], h) * atmosphere.components[i].sigma_s.rgb;
  }
  return s;
}

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(multiple_scattering_lut);
  if (texel.x >= size.x || texel.y >= size.y) return;
  const float Rg = atmosphere.bottom_radius, Rt = atmosphere.top_radius;
  const vec2 h_mu_s = multipleScatteringHMuSFromUv(Rg, Rt, (vec2(texel) + 0.5) / vec2(size), vec2(size));
  const float h = h_mu_s.x, mu_s = h_mu_s.y;
  const float r0 = Rg + h;
  const vec3 s = vec3(sqrt(max(1.0 - mu_s * mu_s, 0.0)), 0.0, mu_s);
  const vec3 o = vec3(0.0, 0.0, r0);
  const float H_top = Rt - Rg;

  vec3 L2 = vec3(0.0), f_ms = vec3(0.0);
  const int n = params.sqrt_directions;
  for (int i = 0; i < n * n; ++i) {
    const float cos_t = 1.0 - 2.0 * (float(i / n) + 0.5) / float(n);
    const float phi = 2.0 * PI * (float(i % n) + 0.5) / float(n);
    const float sin_t = sqrt(max(1.0 - cos_t * cos_t, 0.0));
    const vec3 d = vec3(sin_t * cos(phi), sin_t * sin(phi), cos_t);
    const float mu = cos_t;
    const float t_ground = distanceToGround(r0, mu, h, Rg);
    const bool hits_ground = t_ground >= 0.0;
    const float D = hits_ground ? t_ground : distanceToTopFromInside(r0, mu, h - H_top, Rt);
    vec3 T = vec3(1.0), L = vec3(0.0), F = vec3(0.0);
    const float dt = D / float(params.ray_steps);
    for (int k = 0; k < params.ray_steps; ++k) {
      const float t = (float(k) + 0.5) * dt;
      const vec3 p = o + t * d;
      const float r = length(p);
      const float hp = r - Rg;
      const vec3 sigma_t = extinctionAt(hp);
      const vec3 sigma_s = sigmaSAt(hp);
      const vec3 step_T = exp(-sigma_t * dt);
      // Energy-conserving step: int_0^dt exp(-sigma_t s) ds = (1 - step_T) / sigma_t.
      const vec3 w = T * (1.0 - step_T) / max(sigma_t, vec3(1e-30));
      L += w * sigma_s * (1.0 / (4.0 * PI)) * lookupSunTransmittance(r, dot(p, s) / r);
      F += w * sigma_s;
      T *= step_T;
    }
    if (hits_ground) {
      const vec3 p = o + D * d;
      const float mu_g = dot(normalize(p), s);
      L += T * atmosphere.ground_albedo.rgb / PI * lookupSunIrradiance(Rg, mu_g);
    }
    L2 += L;
    f_ms += F;
  }
  // Uniform sphere sampling: 1/(4 pi) int f dw = mean over the directions; f_ms carries the
  // isotropic phase 1/(4 pi) times the 4 pi of the sphere integral, so it is the mean too.
  L2 /= float(n * n);
  f_ms /= float(n * n);
  vec3 series = vec3(0.0);
  for (int c = 0; c < 3; ++c) {
    const float f = f_ms[c];
    series[c] = abs(1.0 - f) > 1e-4 ? (1.0 - pow(f, float(SERIES_ORDERS))) / (1.0 - f) : float(SERIES_ORDERS);
  }
  imageStore(multiple_scattering_lut, texel, vec4(L2 * series, 1.0));
}
