// The integer hash and random numbers of docs/clouds.md section 2: bit-exact on the GPU and in
// the CPU reference, since both compute it in 32-bit unsigned arithmetic with wrap-around.

// pcg3d (Jarzynski and Olano 2020, "Hash Functions for GPU Rendering").
uvec3 pcg3d(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  return v;
}

// u(k) = float(k >> 8) 2^-24: 24 bits, so exact in float and in [0, 1).
float hashToUnit(uint k) { return float(k >> 8u) * (1.0 / 16777216.0); }
vec3 hashToUnit(uvec3 k) { return vec3(hashToUnit(k.x), hashToUnit(k.y), hashToUnit(k.z)); }

// wrap(i, P) = ((i mod P) + P) mod P. GLSL leaves % undefined for negative operands, so the
// floor division is written out for i < 0.
int wrapLattice(int i, int P) {
  const int q = i >= 0 ? i / P : -((P - 1 - i) / P);
  return i - q * P;
}
ivec3 wrapLattice(ivec3 i, int P) { return ivec3(wrapLattice(i.x, P), wrapLattice(i.y, P), wrapLattice(i.z, P)); }

// Per-noise seed offsets S (section 2); the offset is (seed, 2 seed, 3 seed) + S (mod 2^32).
const uvec3 S_PERLIN = uvec3(0u, 0u, 0u);
const uvec3 S_WORLEY = uvec3(101u, 211u, 307u);
const uvec3 S_WEATHER_COV = uvec3(401u, 503u, 601u);
const uvec3 S_WEATHER_TYPE = uvec3(701u, 809u, 907u);
const uvec3 S_WEATHER_DENS = uvec3(1009u, 1103u, 1201u);
const uvec3 S_CURL = uvec3(1301u, 1409u, 1511u);

uvec3 seedOffset(uint seed, uvec3 S) { return uvec3(seed, 2u * seed, 3u * seed) + S; }

// hash(wrap(i) + seed_offset): the lattice point's three hash words.
uvec3 latticeHash(ivec3 i, int P, uvec3 seed_offset) { return pcg3d(uvec3(wrapLattice(i, P)) + seed_offset); }
