#version 450 core
#extension GL_GOOGLE_include_directive : enable
// cloud_weather: the 512^2 RGBA16F weather map of docs/clouds.md section 4 at texel centres
// x = (i + 0.5) / 512: r coverage noise, g type noise, b density, a 0. The z argument 0.5 is a
// plane through the lattice cells (Perlin noise vanishes on its lattice planes).
#include "../contract/bindings.glsl"
#include "cloud_hash.glsl"
#include "cloud_noise_functions.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba16f) uniform writeonly image2D weather;
#include "../contract/passes/cloud_noise.glsl"

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(weather);
  if (any(greaterThanEqual(texel, size))) return;
  const vec2 x = (vec2(texel) + 0.5) / vec2(size);
  float cov, type, dens;
  PERLIN_FBM(cov, vec3(6.0 * x, 0.5), 6, 4, seedOffset(params.seed, S_WEATHER_COV))
  PERLIN_FBM(type, vec3(3.0 * x, 0.5), 3, 2, seedOffset(params.seed, S_WEATHER_TYPE))
  PERLIN_FBM(dens, vec3(4.0 * x, 0.5), 4, 3, seedOffset(params.seed, S_WEATHER_DENS))
  imageStore(weather, texel,
             vec4(saturate(0.5 + 0.5 * cov), saturate(0.5 + 0.7 * type), saturate(0.75 + 0.5 * dens), 0.0));
}
