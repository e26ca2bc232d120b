#version 450 core
#extension GL_GOOGLE_include_directive : enable
// lighting_ambient: the radiance of the sky and the lit ground seen from a point (no sun disc),
// projected on the real SH of degree <= 2 in the world frame:
//   c_k = int L(w) Y_k(w) dw  ~  4 pi / N sum_i L(w_i) Y_k(w_i),
// and the irradiance on the two faces of a horizontal surface at the point (its own up u),
//   E_up = int_{w.u > 0} L(w) (w.u) dw,  E_down = int_{w.u < 0} L(w) |w.u| dw,
// N = 32^2 directions stratified in (cos theta, phi) of the world frame, 2 x 2 per invocation,
// each the per-pixel march of sky.frag (transmittance and multiple-scattering LUTs, march_steps
// steps) and, where the ray ends on the planet, its Lambertian ground lit by the sun and the
// irradiance LUT. Writes c_k to texels (k, 0), k = 0..8, E_up to (9, 0), E_down to (10, 0). The
// clouds are not in it (their dimming of the sky dome is not modelled, docs/clouds.md section 6).
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/ray_sphere.glsl"
#include "../common/view.glsl"
#include "../contract/atmosphere_block.glsl"
#include "../atmosphere/medium.glsl"
#include "../atmosphere/phase.glsl"
#include "../model/lut_mapping.glsl"
#include "../model/sh_basis.glsl"
#include "../atmosphere/sh_source.glsl"
#include "../atmosphere/transmittance_lookup.glsl"
#include "../atmosphere/multiple_scattering_lookup.glsl"
#include "../atmosphere/scattering_march.glsl"
#include "../contract/passes/lighting.glsl"

const int SIDE = 16;  // SIDE^2 invocations
const int SUB = 2;    // SUB^2 directions each: (SIDE SUB)^2 in all
layout(local_size_x = SIDE, local_size_y = SIDE) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform writeonly image2D lighting_result;
layout(binding = UNIT_IRRADIANCE) uniform sampler2D irradiance_lut;

shared vec3 partial[SIDE * SIDE];

// Y_k(w), w = (x, y, z) a unit vector of the world frame (sky/lighting.h's order).
void shBasis9(vec3 w, out float y[9]) {
  y[0] = 0.282095;
  y[1] = 0.488603 * w.y;
  y[2] = 0.488603 * w.z;
  y[3] = 0.488603 * w.x;
  y[4] = 1.092548 * w.x * w.y;
  y[5] = 1.092548 * w.y * w.z;
  y[6] = 0.315392 * (3.0 * w.z * w.z - 1.0);
  y[7] = 1.092548 * w.x * w.z;
  y[8] = 0.546274 * (w.x * w.x - w.y * w.y);
}

vec3 groundRadiance(vec3 ground_point, vec3 s) {
  const float R = atmosphere.bottom_radius;
  const vec3 n = normalize(ground_point);
  const float mu_g = dot(n, s);
  const vec2 uv = irradianceUvFromHMuS(R, atmosphere.top_radius, 0.0, mu_g, vec2(textureSize(irradiance_lut, 0)));
  const vec3 E = atmosphere.solar_irradiance.rgb * lookupSunIrradiance(R, mu_g) +
                 exp(textureLod(irradiance_lut, uv, 0.0).rgb);  // the LUT holds ln E (irradiance_lut.comp)
  return atmosphere.ground_albedo.rgb / PI * E;
}

// The radiance the point receives from direction d (seen looking along d; local frame).
vec3 radianceAlong(vec3 d) {
  const float R = atmosphere.bottom_radius, Rt = atmosphere.top_radius;
  vec3 o = params.position.xyz + vec3(0.0, 0.0, R);  // planet-centred
  float h0 = params.position.w;
  float r0 = length(o);
  float mu = dot(o, d) / r0;
  const vec3 s = view.sun_direction.xyz;
  const bool from_above = h0 > Rt - R;
  if (from_above) {
    float t_in;
    if (!enterAtmosphereFromAbove(o / r0, r0, d, Rt, o, mu, t_in)) return vec3(0.0);
    r0 = Rt;
    h0 = Rt - R;
  }
  bool hits_ground;
  const float D = viewRayLength(r0, h0, mu, hits_ground);
  const MarchResult m = marchScattering(o, h0, d, s, D, params.march_steps, from_above && hits_ground);
  vec3 L = m.radiance;
  if (hits_ground) L += m.transmittance * groundRadiance(o + D * d, s);
  return L;
}

void main() {
  const uint i = gl_LocalInvocationIndex;
  const float n = float(SIDE * SUB);
  const vec3 up = normalize(params.position.xyz + vec3(0.0, 0.0, atmosphere.bottom_radius));
  vec3 c[9];
  for (int k = 0; k < 9; ++k) c[k] = vec3(0.0);
  vec3 e_up = vec3(0.0), e_down = vec3(0.0);
  for (int sy = 0; sy < SUB; ++sy) {
    for (int sx = 0; sx < SUB; ++sx) {
      const float u = (float(int(gl_LocalInvocationID.y) * SUB + sy) + 0.5) / n;
      const float phi = 2.0 * PI * (float(int(gl_LocalInvocationID.x) * SUB + sx) + 0.5) / n;
      const float cos_t = 1.0 - 2.0 * u;  // uniform in cos theta: equal solid angles
      const float sin_t = sqrt(max(1.0 - cos_t * cos_t, 0.0));
      const vec3 w = vec3(sin_t * cos(phi), sin_t * sin(phi), cos_t);  // world frame
      const vec3 d = normalize(w.x * params.world_x.xyz + w.y * params.world_y.xyz + w.z * params.world_z.xyz);
      const vec3 L = radianceAlong(d);
      float y[9];
      shBasis9(w, y);
      for (int k = 0; k < 9; ++k) c[k] += L * y[k];
      const float cos_up = dot(d, up);
      if (cos_up > 0.0) e_up += L * cos_up;
      else e_down -= L * cos_up;
    }
  }
  // One value at a time: a tree reduction over the invocations; each direction stands for
  // 4 pi / N sr.
  const float weight = 4.0 * PI / (n * n);
  for (int k = 0; k < 11; ++k) {
    partial[i] = k < 9 ? c[k] : (k == 9 ? e_up : e_down);
    barrier();
    for (uint stride = uint(SIDE * SIDE) / 2u; stride > 0u; stride /= 2u) {
      if (i < stride) partial[i] += partial[i + stride];
      barrier();
    }
    if (i == 0u) imageStore(lighting_result, ivec2(k, 0), vec4(partial[0] * weight, 1.0));
    barrier();
  }
}
