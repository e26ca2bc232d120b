#version 450 core
#extension GL_GOOGLE_include_directive : enable
// directional_ms_lut: multiple scattering by successive orders on a compressed grid. In a
// spherically symmetric atmosphere the radiance arriving at a point depends on its altitude h, the
// sun's mu_s and the direction in the local frame; this LUT keeps, per (h, mu_s) texel, that
// direction dependence as the 10 azimuth-even real SH of degree <= 3 (sh_basis.glsl), for unit
// solar irradiance. One dispatch per order n (`params.order`):
//   n = 1: L1(w) = int_0^d T sum_i rho_i sigma_s,i p_i(w . s) T_sun dt + T (albedo/pi) mu_g T_sun(ground)
//   n > 1: L_n(w) = int_0^d T J_n(x_t, w) dt + T (albedo/pi) E_{n-1}(ground),
//          J_n from the SH of L_{n-1} at x_t by Funk-Hecke, E_{n-1} from it by the clamped cosine
//          (sh_source.glsl);
// each L_n projected on the SH (c_k = int L_n Y_k dw) into `order_out`, and added to `total`.
// directional_ms_tail.comp then adds the orders above the last explicit one as a geometric tail.
// A viewer's multiple-scattering source is J_{>=2}(d) = Funk-Hecke of `total`, except for the Mie
// table's component (atmosphere.mie_table_component, when params.mie_modes > 0): its source is
// tabulated per texel as ln J_M over view directions (ms_directions.glsl), from the same marched
// field per azimuthal Fourier mode, for the viewer (`mie_total`) and for the next order's source
// (`mie_order`), since degree-3 SH cannot carry its phase through the planet's shadow.
#include "../common/constants.glsl"
#include "../common/gauss_legendre.glsl"
#include "../contract/bindings.glsl"
#include "../common/ray_sphere.glsl"
#include "../contract/atmosphere_block.glsl"
#include "medium.glsl"
#include "phase.glsl"
#include "../model/lut_mapping.glsl"
#include "../model/sh_basis.glsl"
#include "sh_source.glsl"
#include "transmittance_lookup.glsl"
#include "planet_shadow.glsl"
#include "ms_directions.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform image2DArray total;
layout(binding = IMAGE_OUT_1, rgba32f) uniform writeonly image2DArray order_out;
layout(binding = UNIT_PREVIOUS_ORDER) uniform sampler2DArray previous_order;
// The Mie table (params.mie_modes > 0): its running total and this order's J_M (both ln J_M),
// the previous order's (the component's source for this order), and the azimuthal kernels of
// directional_ms_mie_kernel.comp.
layout(binding = IMAGE_OUT_3, rgba32f) uniform image2DArray mie_total;
layout(binding = IMAGE_OUT_4, rgba32f) uniform writeonly image2DArray mie_order;
layout(binding = UNIT_PREVIOUS_MIE_ORDER) uniform sampler2DArray previous_mie_order;
layout(binding = UNIT_MS_MIE_KERNEL) uniform sampler2DArray mie_kernel;
#include "../contract/passes/multiple_scattering_lut.glsl"

void main() {
  const ivec3 size = imageSize(total);
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (texel.x >= size.x || texel.y >= size.y) return;
  const float Rg = atmosphere.bottom_radius, Rt = atmosphere.top_radius;
  const vec2 lut_size = vec2(size.xy);
  const vec2 uv_here = (vec2(texel) + 0.5) / lut_size;
  const vec2 h_mu_s = multipleScatteringHMuSFromUv(Rg, Rt, uv_here, lut_size);
  const float h = h_mu_s.x, mu_s = h_mu_s.y;
  const float r0 = Rg + h;
  const vec3 s = vec3(sqrt(max(1.0 - mu_s * mu_s, 0.0)), 0.0, mu_s);
  const vec3 o = vec3(0.0, 0.0, r0);
  const float H_top = Rt - Rg;

  // Directions: cos(theta) on Gauss-Legendre panels on each side of the horizon (ms_directions.glsl),
  // phi on [0, pi] (the field is even in phi, so the half circle counts twice).
  // `params.sqrt_directions` is the number of phi samples.
  vec3 c[10];
  for (int k = 0; k < 10; ++k) c[k] = vec3(0.0);
  const float mu_h = msHorizonCosine(Rg, r0);
  const int n_phi = params.sqrt_directions;
  const int panels = params.order == 1 ? COSINE_PANELS : HIGHER_PANELS;
  // The Mie table: the cosine series of the field along each node's azimuths, a_m (m < modes),
  // and per view row mu_o the sums over nodes of w_i a_m K_m(mu_o, mu_i) (ms_directions.glsl,
  // directional_ms_mie_kernel.comp).
  const int modes = min(params.mie_modes, n_phi);
  const int kernel_first = params.order == 1 ? 0 : 16 * COSINE_PANELS;
  vec3 series[MIE_TABLE_MODES];
  vec3 mie_modes[MIE_TABLE_COS * MIE_TABLE_MODES];
  for (int m = 0; m < MIE_TABLE_MODES; ++m) series[m] = vec3(0.0);
  for (int k = 0; k < MIE_TABLE_COS * MIE_TABLE_MODES; ++k) mie_modes[k] = vec3(0.0);
  for (int i = 0; i < 16 * panels * n_phi; ++i) {
    const int node = i / n_phi;
    const vec2 node_cos = msCosineNode(node, panels, mu_h);
    const float cos_t = node_cos.x;
    const float phi = msAzimuthNode(i % n_phi, n_phi);
    const float dir_weight = node_cos.y * 2.0 * PI / float(n_phi);
    const float sin_t = sqrt(max(1.0 - cos_t * cos_t, 0.0));
    const vec3 d = vec3(sin_t * cos(phi), sin_t * sin(phi), cos_t);
    const float nu = dot(d, s);
    const float t_ground = distanceToGround(r0, cos_t, h, Rg);
    const bool hits_ground = t_ground >= 0.0;
    const float D = hits_ground ? t_ground : distanceToTopFromInside(r0, cos_t, h - H_top, Rt);
    vec3 L = vec3(0.0), T = vec3(1.0);
    // Uniform steps, in pieces where the ray crosses the edge of the planet's shadow
    // (planet_shadow.glsl): from a texel in the shadow the light comes from the lit part of the
    // ray beyond it, which whole-ray steps (37 km on a horizontal ray) step over.
    const MarchPieces pieces = shadowPieces(o, h, d, s, D, params.ray_steps);
    for (int k = 0; k < params.ray_steps; ++k) {
      float t, dt;
      pieceStep(pieces, k, false, false, t, dt);
      const vec3 p = o + t * d;
      const float r = length(p);
      const float hp = r - Rg;
      const float mu_sp = dot(p, s) / r;
      vec3 sigma_t = vec3(0.0), single = vec3(0.0);
      for (int j = 0; j < MAX_COMPONENTS; ++j) {
        if (j < atmosphere.component_count) {
          const MediumComponent m = atmosphere.components[j];
          const float rho = componentDensity(m, hp);
          sigma_t += rho * (m.sigma_s.rgb + m.sigma_a.rgb);
          single += rho * m.sigma_s.rgb * componentPhase(m, nu);
        }
      }
      vec3 source;
      if (params.order == 1) {
        source = single * lookupSunTransmittance(r, mu_sp);
      } else {
        const vec2 uv = multipleScatteringUvFromHMuS(Rg, Rt, hp, mu_sp, lut_size);
        const vec3 coord = shCoordinates(p, r, mu_sp, d, s);
        const int mie = modes > 0 ? atmosphere.mie_table_component : -1;
        source = shSource(previous_order, uv, hp, coord, mie);
        if (mie >= 0) {
          const MediumComponent c = atmosphere.components[mie];
          source += componentDensity(c, hp) * c.sigma_s.rgb *
                    mieTableSource(previous_mie_order, uv, msHorizonCosine(Rg, r), coord);
        }
      }
      const vec3 step_T = exp(-sigma_t * dt);
      L += T * source * (1.0 - step_T) / max(sigma_t, vec3(1e-30));
      T *= step_T;
    }
    if (hits_ground) {
      const vec3 p = o + D * d;
      const float mu_g = dot(normalize(p), s);
      const vec3 E = params.order == 1 ? lookupSunIrradiance(Rg, mu_g)
                                : shIrradianceUp(previous_order, multipleScatteringUvFromHMuS(Rg, Rt, 0.0, mu_g, lut_size));
      L += T * atmosphere.ground_albedo.rgb / PI * E;
    }
    for (int k = 0; k < 10; ++k) c[k] += dir_weight * L * shBasis(k, d.z, d.x, sin_t * sin_t);
    if (modes > 0) {
      // a_m = (1 or 2) / n_phi sum_j L(phi_j) cos(m phi_j), the mirrored half included.
      for (int m = 0; m < modes; ++m) series[m] += L * (cos(float(m) * phi) * (m == 0 ? 1.0 : 2.0) / float(n_phi));
      if (i % n_phi == n_phi - 1) {
        for (int o = 0; o < MIE_TABLE_COS; ++o) {
          for (int m4 = 0; 4 * m4 < modes; ++m4) {
            const vec4 k = node_cos.y * texelFetch(mie_kernel, ivec3(kernel_first + node, o, texel.y * (MIE_TABLE_MODES / 4) + m4), 0);
            for (int q = 0; q < 4; ++q) {
              if (4 * m4 + q < modes) mie_modes[o * MIE_TABLE_MODES + 4 * m4 + q] += k[q] * series[4 * m4 + q];
            }
          }
        }
        for (int m = 0; m < MIE_TABLE_MODES; ++m) series[m] = vec3(0.0);
      }
    }
  }
  if (modes > 0) {
    // J_M(mu_o, phi_o) = sum_m (sum_i w_i a_m K_m) cos(m phi_o); the total stored as ln J_M (as
    // sh_encoding.glsl stores c_0: interpolated geometrically across texels).
    for (int o = 0; o < MIE_TABLE_COS; ++o) {
      for (int j = 0; j < MIE_TABLE_PHI; ++j) {
        const float phi_o = mieTableAzimuth(j);
        vec3 J = vec3(0.0);
        for (int m = 0; m < modes; ++m) J += mie_modes[o * MIE_TABLE_MODES + m] * cos(float(m) * phi_o);
        // The cosine series of a narrow glow rings below zero away from it.
        J = max(J, vec3(0.0));
        const ivec3 at = ivec3(texel, o * MIE_TABLE_PHI + j);
        const vec3 before = params.order == 1 ? vec3(0.0) : shDecodeC0(imageLoad(mie_total, at).rgb);
        imageStore(mie_total, at, vec4(shEncodeC0(before + J), 1.0));
        imageStore(mie_order, at, vec4(shEncodeC0(J), 1.0));
      }
    }
  }

  // Both images are stored as sh_encoding.glsl says: ln c_0, then c_k / c_0.
  vec3 t[10];
  const vec3 t0_before = params.order == 1 ? vec3(0.0) : shDecodeC0(imageLoad(total, ivec3(texel, 0)).rgb);
  for (int k = 0; k < 10; ++k) {
    const vec3 before = params.order == 1 ? vec3(0.0) : k == 0 ? t0_before : t0_before * imageLoad(total, ivec3(texel, k)).rgb;
    t[k] = before + c[k];
  }
  imageStore(total, ivec3(texel, 0), vec4(shEncodeC0(t[0]), 1.0));
  imageStore(order_out, ivec3(texel, 0), vec4(shEncodeC0(c[0]), 1.0));
  for (int k = 1; k < 10; ++k) {
    imageStore(total, ivec3(texel, k), vec4(shEncodeRatio(t[k], t[0]), 1.0));
    imageStore(order_out, ivec3(texel, k), vec4(shEncodeRatio(c[k], c[0]), 1.0));
  }
}
