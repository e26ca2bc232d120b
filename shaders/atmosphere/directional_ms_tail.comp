#version 450 core
#extension GL_GOOGLE_include_directive : enable
// directional_ms_tail: the orders above the last explicit one (N) of directional_ms_lut, as a
// geometric series with one ratio per channel for the whole atmosphere,
//   q = sum_texels c^N_0 / sum_texels c^{N-1}_0   (c_0: the isotropic SH coefficient),
//   total += c^N q / (1 - q),   q clamped to <= 0.95 (bounded where a dense medium drives q to 1).
// The ratio of successive orders tends to the transport operator's dominant eigenvalue, a global
// property; a per-texel ratio is not: in the Earth's shadow each order spreads further in, so
// c^N / c^{N-1} there approaches 1 and overestimated the twilight sky several-fold (measured).
// One workgroup: a shared-memory reduction, then every invocation updates its share of texels.
// All three images are stored as sh_encoding.glsl says (ln c_0, then c_k / c_0). The Mie table
// (params.mie_modes > 0) gets the same tail: ln J_M += J^N_M q / (1 - q).
#include "../contract/bindings.glsl"
#include "sh_encoding.glsl"
#include "../contract/lut_shapes.glsl"
#include "../contract/passes/multiple_scattering_lut.glsl"
layout(local_size_x = 256) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform image2DArray total;
layout(binding = IMAGE_OUT_1, rgba32f) uniform readonly image2DArray last_order;      // c^N
layout(binding = IMAGE_IN_2, rgba32f) uniform readonly image2DArray previous_order;  // c^{N-1}
layout(binding = IMAGE_OUT_3, rgba32f) uniform image2DArray mie_total;                // ln J_M
layout(binding = IMAGE_OUT_4, rgba32f) uniform readonly image2DArray mie_order;       // ln J^N_M

const float MAX_RATIO = 0.95;
shared vec3 sum_last[256];
shared vec3 sum_previous[256];

void main() {
  const ivec2 size = imageSize(total).xy;
  const int count = size.x * size.y;
  const int id = int(gl_LocalInvocationIndex);
  vec3 a = vec3(0.0), b = vec3(0.0);
  for (int i = id; i < count; i += 256) {
    const ivec2 t = ivec2(i % size.x, i / size.x);
    a += shDecodeC0(imageLoad(last_order, ivec3(t, 0)).rgb);
    b += shDecodeC0(imageLoad(previous_order, ivec3(t, 0)).rgb);
  }
  sum_last[id] = a;
  sum_previous[id] = b;
  barrier();
  for (int stride = 128; stride > 0; stride /= 2) {
    if (id < stride) {
      sum_last[id] += sum_last[id + stride];
      sum_previous[id] += sum_previous[id + stride];
    }
    barrier();
  }
  const vec3 q = clamp(sum_last[0] / max(sum_previous[0], vec3(1e-30)), vec3(0.0), vec3(MAX_RATIO));
  const vec3 tail = q / (1.0 - q);
  for (int i = id; i < count; i += 256) {
    const ivec2 t = ivec2(i % size.x, i / size.x);
    const vec3 c0 = shDecodeC0(imageLoad(last_order, ivec3(t, 0)).rgb);
    const vec3 t0 = shDecodeC0(imageLoad(total, ivec3(t, 0)).rgb);
    const vec3 t0_new = t0 + c0 * tail;
    for (int k = 1; k < 10; ++k) {
      const vec3 ck = c0 * imageLoad(last_order, ivec3(t, k)).rgb, tk = t0 * imageLoad(total, ivec3(t, k)).rgb;
      imageStore(total, ivec3(t, k), vec4(shEncodeRatio(tk + ck * tail, t0_new), 1.0));
    }
    imageStore(total, ivec3(t, 0), vec4(shEncodeC0(t0_new), 1.0));
  }
  if (params.mie_modes > 0) {
    for (int i = id; i < count * MIE_TABLE_LAYERS; i += 256) {
      const ivec3 at = ivec3((i / MIE_TABLE_LAYERS) % size.x, (i / MIE_TABLE_LAYERS) / size.x, i % MIE_TABLE_LAYERS);
      const vec3 J = shDecodeC0(imageLoad(mie_total, at).rgb) + shDecodeC0(imageLoad(mie_order, at).rgb) * tail;
      imageStore(mie_total, at, vec4(shEncodeC0(J), 1.0));
    }
  }
}
