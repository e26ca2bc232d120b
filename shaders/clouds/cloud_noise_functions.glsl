// Noise primitives of docs/clouds.md section 3, x in lattice-cell units, P the integer period in
// cells. Needs cloud_hash.glsl. Loops have constant trip counts (8 corners, 27 cells, octaves
// given as constants by the callers) so llvmpipe unrolls them (docs/llvmpipe.md).

// The 12 edge gradients, in the contract's order.
const vec3 PERLIN_GRADIENTS[12] = vec3[12](
    vec3(1, 1, 0), vec3(-1, 1, 0), vec3(1, -1, 0), vec3(-1, -1, 0), vec3(1, 0, 1), vec3(-1, 0, 1),
    vec3(1, 0, -1), vec3(-1, 0, -1), vec3(0, 1, 1), vec3(0, -1, 1), vec3(0, 1, -1), vec3(0, -1, -1));

// Quintic fade w(t) = t^3 (t (6 t - 15) + 10).
vec3 perlinFade(vec3 t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// Gradient noise: trilinear blend (quintic weights) of dot(g_k, f - k) over the cell's corners.
float perlin(vec3 x, int P, uvec3 seed_offset) {
  const vec3 fi = floor(x);
  const ivec3 i = ivec3(fi);
  const vec3 f = x - fi;
  const vec3 w = perlinFade(f);
  float value = 0.0;
  for (int c = 0; c < 8; ++c) {
    const ivec3 k = ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    const uvec3 h = latticeHash(i + k, P, seed_offset);
    const float v = dot(PERLIN_GRADIENTS[h.x % 12u], f - vec3(k));
    const vec3 wk = mix(1.0 - w, w, vec3(k));
    value += wk.x * wk.y * wk.z * v;
  }
  return value;
}

// pfbm(x, P, n) = sum_{o<n} 0.5^o perlin(2^o x, 2^o P) / sum_{o<n} 0.5^o. The octave count is a
// compile-time constant at each call site (a macro) so the loop unrolls.
#define PERLIN_FBM(result, x, P, n, seed_offset)                          \
  {                                                                       \
    float sum_ = 0.0, norm_ = 0.0, amp_ = 1.0, freq_ = 1.0;               \
    for (int o_ = 0; o_ < (n); ++o_) {                                    \
      sum_ += amp_ * perlin(freq_ * (x), int(freq_) * (P), seed_offset);  \
      norm_ += amp_;                                                      \
      amp_ *= 0.5;                                                        \
      freq_ *= 2.0;                                                       \
    }                                                                     \
    result = sum_ / norm_;                                                \
  }

// Cellular noise: one feature point per cell at j + u(hash(j)); value saturate(1 - F1), F1 the
// distance to the nearest feature point of the 27 cells around floor(x).
float worley(vec3 x, int P, uvec3 seed_offset) {
  const vec3 fi = floor(x);
  const ivec3 i = ivec3(fi);
  float f1_sq = 1e30;
  for (int c = 0; c < 27; ++c) {
    const ivec3 j = i + ivec3(c % 3, (c / 3) % 3, c / 9) - 1;
    const vec3 feature = vec3(j) + hashToUnit(latticeHash(j, P, seed_offset));
    const vec3 r = x - feature;
    f1_sq = min(f1_sq, dot(r, r));
  }
  return clamp(1.0 - sqrt(f1_sq), 0.0, 1.0);
}

// wfbm(x, F) = 0.625 worley(F x, F) + 0.25 worley(2F x, 2F) + 0.125 worley(4F x, 4F), x in the
// unit tile.
float worleyFbm(vec3 x, int F, uvec3 seed_offset) {
  const float f = float(F);
  return 0.625 * worley(f * x, F, seed_offset) + 0.25 * worley(2.0 * f * x, 2 * F, seed_offset) +
         0.125 * worley(4.0 * f * x, 4 * F, seed_offset);
}

float remap(float v, float a, float b, float c, float d) { return c + (v - a) * (d - c) / (b - a); }
float saturate(float v) { return clamp(v, 0.0, 1.0); }
