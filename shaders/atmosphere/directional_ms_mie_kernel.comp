#version 450 core
#extension GL_GOOGLE_include_directive : enable
// directional_ms_mie_kernel: the azimuthal kernels with which directional_ms_lut.comp scatters
// its marched field by the Mie table's component (atmosphere.mie_table_component). With the field
// on the bake's nodes interpolated in azimuth by its cosine series,
//   L(mu_i, phi) = sum_m a_m(mu_i) cos(m phi),
// the component's source towards view direction (mu_o, phi_o) is
//   J_M(mu_o, phi_o) = sum_i w_i sum_m a_m(mu_i) K_m(mu_o, mu_i) cos(m phi_o),
//   K_m(mu_o, mu_i) = int_0^2pi p(mu_o mu_i + s_o s_i cos psi) cos(m psi) dpsi,
// the azimuth integral of the phase done here once per mode and altitude row (the nodes mu_i and
// the view rows mu_o are placed against the row's horizon), so that the bake only point-samples
// the cosine axis. A per-direction quadrature of the phase instead needs the field on 16
// azimuths and 256 x 512 phase evaluations per texel (tests/bench/sh_truncation.py). The kernels
// are normalised so that sum_i w_i K_0(mu_o, mu_i) = 1 (the phase's integral over the sphere):
// the point quadrature then conserves energy for any g, |g| -> 1 included, where the peak falls
// between nodes.
// Image: x = node (16 COSINE_PANELS of order 1, then 16 HIGHER_PANELS of the higher orders),
// y = view row mu_o, layer = altitude row * MIE_TABLE_MODES / 4 + m / 4, component m % 4.
#include "../common/constants.glsl"
#include "../common/gauss_legendre.glsl"
#include "../contract/bindings.glsl"
#include "../contract/atmosphere_block.glsl"
#include "medium.glsl"
#include "phase.glsl"
#include "../model/lut_mapping.glsl"
#include "ms_directions.glsl"
#include "../contract/passes/multiple_scattering_lut.glsl"

// Azimuth midpoints on [0, pi] (the integrand is even in psi), 2.8 deg apart: at the earth's
// Cornette-Shanks g 0.8, 32 / 64 / 128 give the same table to 0.01% (sh_truncation.py).
const int PSI_NODES = 64;
layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform image2DArray kernel_out;

void main() {
  const int view_row = int(gl_GlobalInvocationID.x), row = int(gl_GlobalInvocationID.y);
  if (view_row >= MIE_TABLE_COS || row >= params.lut_rows) return;
  const float Rg = atmosphere.bottom_radius, Rt = atmosphere.top_radius;
  const MediumComponent c = atmosphere.components[atmosphere.mie_table_component];
  const vec2 lut_size = vec2(float(params.lut_rows), float(params.lut_rows));
  const float h = multipleScatteringHMuSFromUv(Rg, Rt, vec2(0.5, (float(row) + 0.5) / lut_size.y), lut_size).x;
  const float mu_h = msHorizonCosine(Rg, Rg + h);
  const float mu_o = mieTableCosine(view_row, mu_h);
  const float s_o = sqrt(max(1.0 - mu_o * mu_o, 0.0));
  const int modes = params.mie_modes;
  const float dpsi = 2.0 * PI / float(PSI_NODES);  // both halves of the circle
  for (int set = 0; set < 2; ++set) {
    const int panels = set == 0 ? COSINE_PANELS : HIGHER_PANELS;
    const int first = set == 0 ? 0 : 16 * COSINE_PANELS;
    float norm = 0.0;
    for (int node = 0; node < 16 * panels; ++node) {
      const vec2 mu_w = msCosineNode(node, panels, mu_h);
      const float s_i = sqrt(max(1.0 - mu_w.x * mu_w.x, 0.0));
      float k[MIE_TABLE_MODES];
      for (int m = 0; m < MIE_TABLE_MODES; ++m) k[m] = 0.0;
      for (int q = 0; q < PSI_NODES; ++q) {
        const float psi = PI * (float(q) + 0.5) / float(PSI_NODES);
        const float c1 = cos(psi);
        const float p = componentPhase(c, mu_o * mu_w.x + s_o * s_i * c1) * dpsi;
        // cos(m psi) by the recurrence cos(m psi) = 2 cos psi cos((m-1) psi) - cos((m-2) psi).
        float prev = 1.0, cur = c1;
        k[0] += p;
        for (int m = 1; m < modes; ++m) {
          k[m] += p * cur;
          const float next = 2.0 * c1 * cur - prev;
          prev = cur;
          cur = next;
        }
      }
      norm += mu_w.y * k[0];
      for (int m4 = 0; m4 < MIE_TABLE_MODES / 4; ++m4) {
        imageStore(kernel_out, ivec3(first + node, view_row, row * (MIE_TABLE_MODES / 4) + m4),
                   vec4(k[4 * m4], k[4 * m4 + 1], k[4 * m4 + 2], k[4 * m4 + 3]));
      }
    }
    // An invocation sees its own image stores in program order.
    for (int node = 0; node < 16 * panels; ++node) {
      for (int m4 = 0; m4 < MIE_TABLE_MODES / 4; ++m4) {
        const ivec3 at = ivec3(first + node, view_row, row * (MIE_TABLE_MODES / 4) + m4);
        imageStore(kernel_out, at, imageLoad(kernel_out, at) / norm);
      }
    }
  }
}
