#version 450 core
#extension GL_GOOGLE_include_directive : enable
// cloud_noise: the seed's noise volumes (docs/clouds.md section 4), one permutation each:
//   CLOUD_NOISE_VOLUME 0: cloud_base_noise   128^3 R16F  B(x)
//                      1: cloud_detail_noise  32^3 R16F  D(x)
//                      2: cloud_curl_noise   128^2 RG16F C(x, y)
// Texel i of an N-texel axis is evaluated at its centre x = (i + 0.5) / N of the unit tile.
#ifndef CLOUD_NOISE_VOLUME
#define CLOUD_NOISE_VOLUME 0
#endif
#include "../contract/bindings.glsl"
#include "cloud_hash.glsl"
#include "cloud_noise_functions.glsl"

#include "../contract/passes/cloud_noise.glsl"

#if CLOUD_NOISE_VOLUME == 2
layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rg16f) uniform writeonly image2D volume;
#else
layout(local_size_x = GROUP_SIZE_3D, local_size_y = GROUP_SIZE_3D, local_size_z = GROUP_SIZE_3D) in;
layout(binding = IMAGE_OUT_0, r16f) uniform writeonly image3D volume;
#endif

// B(x) = saturate(remap(pw, lf - 1, 1, 0, 1)), pw = saturate(remap(p01, w4 - 1, 1, 0, 1)):
// Perlin-Worley base shape eroded by a low-frequency Worley fBm.
float baseNoise(vec3 x) {
  const uvec3 perlin_seed = seedOffset(params.seed, S_PERLIN), worley_seed = seedOffset(params.seed, S_WORLEY);
  float p;
  PERLIN_FBM(p, 4.0 * x, 4, 5, perlin_seed)
  const float p01 = saturate(0.5 + 0.5 * p);
  // wfbm(x, F) = 0.625 w_F + 0.25 w_2F + 0.125 w_4F with w_F = worley(F x, F): the three fBms
  // share their octaves, so each of the 5 distinct Worley frequencies is evaluated once (the
  // same float operations as worleyFbm, so the same values).
  const float w_4 = worley(4.0 * x, 4, worley_seed), w_8 = worley(8.0 * x, 8, worley_seed);
  const float w_16 = worley(16.0 * x, 16, worley_seed), w_32 = worley(32.0 * x, 32, worley_seed);
  const float w_64 = worley(64.0 * x, 64, worley_seed);
  const float w4 = 0.625 * w_4 + 0.25 * w_8 + 0.125 * w_16;
  const float w8 = 0.625 * w_8 + 0.25 * w_16 + 0.125 * w_32;
  const float w16 = 0.625 * w_16 + 0.25 * w_32 + 0.125 * w_64;
  const float lf = 0.625 * w4 + 0.25 * w8 + 0.125 * w16;
  const float pw = saturate(remap(p01, w4 - 1.0, 1.0, 0.0, 1.0));
  return saturate(remap(pw, lf - 1.0, 1.0, 0.0, 1.0));
}

// D(x) = 0.625 wfbm(x, 2) + 0.25 wfbm(x, 4) + 0.125 wfbm(x, 8).
float detailNoise(vec3 x) {
  const uvec3 worley_seed = seedOffset(params.seed, S_WORLEY);
  // The three fBms share octaves: 5 distinct Worley frequencies (see baseNoise).
  const float w_2 = worley(2.0 * x, 2, worley_seed), w_4 = worley(4.0 * x, 4, worley_seed);
  const float w_8 = worley(8.0 * x, 8, worley_seed), w_16 = worley(16.0 * x, 16, worley_seed);
  const float w_32 = worley(32.0 * x, 32, worley_seed);
  return 0.625 * (0.625 * w_2 + 0.25 * w_4 + 0.125 * w_8) + 0.25 * (0.625 * w_4 + 0.25 * w_8 + 0.125 * w_16) +
         0.125 * (0.625 * w_8 + 0.25 * w_16 + 0.125 * w_32);
}

// psi(x, y) = pfbm((4x, 4y, 0.5), 4, 3): the stream function whose curl distorts the detail.
float streamFunction(vec2 xy) {
  float psi;
  PERLIN_FBM(psi, vec3(4.0 * xy, 0.5), 4, 3, seedOffset(params.seed, S_CURL))
  return psi;
}

void main() {
#if CLOUD_NOISE_VOLUME == 2
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(volume);
  if (any(greaterThanEqual(texel, size))) return;
  const vec2 x = (vec2(texel) + 0.5) / vec2(size);
  // C = (dpsi/dy, -dpsi/dx) / 32 by central differences with step 1/128.
  const float h = 1.0 / 128.0;
  const float dpsi_dx = (streamFunction(x + vec2(h, 0.0)) - streamFunction(x - vec2(h, 0.0))) / (2.0 * h);
  const float dpsi_dy = (streamFunction(x + vec2(0.0, h)) - streamFunction(x - vec2(0.0, h))) / (2.0 * h);
  imageStore(volume, texel, vec4(dpsi_dy / 32.0, -dpsi_dx / 32.0, 0.0, 0.0));
#else
  const ivec3 texel = ivec3(gl_GlobalInvocationID);
  const ivec3 size = imageSize(volume);
  if (any(greaterThanEqual(texel, size))) return;
  const vec3 x = (vec3(texel) + 0.5) / vec3(size);
#if CLOUD_NOISE_VOLUME == 0
  imageStore(volume, texel, vec4(baseNoise(x)));
#else
  imageStore(volume, texel, vec4(detailNoise(x)));
#endif
#endif
}
