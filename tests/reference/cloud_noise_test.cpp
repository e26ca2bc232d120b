// The cloud noise of docs/clouds.md sections 2-4: hash vectors worked by hand, Perlin and Worley
// properties, the baked volumes and the GL_LINEAR + GL_REPEAT lookups.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/cloud_noise.h"
#include "reference/rng.h"

namespace sky::ref::clouds {
namespace {

// pcg3d by hand (all mod 2^32, hex):
// (0, 0, 0):
//   v = v * 1664525 + 1013904223          -> (3c6ef35f, 3c6ef35f, 3c6ef35f)
//   x += y z: 3c6ef35f^2 = 95017d41 (low 32 bits), + 3c6ef35f = d17070a0
//   y += z x: 3c6ef35f * d17070a0 = 5861ab60, + 3c6ef35f = 94d09ebf
//   z += x y: d17070a0 * 94d09ebf = aa66c760, + 3c6ef35f = e6d5babf
//   v ^= v >> 16                          -> (d170a1d0, 94d00a6f, e6d55c6a)
//   second mix                            -> (9bafd7c6, a8e88a6b, 3f15482c)
// (1, 2, 3): LCG -> (3c88596c, 3ca1bf79, 3cbb2586); mix -> (93420fc2, d8330905, 43394650);
//   xorshift -> (93429c80, d833d136, 43390569); mix -> (fa9f79a6, 48f2f44c, 596f5ab1)
// (ffffffff, 0, 7): LCG -> (3c558d52, 3c6ef35f, 3d20bdba) (ffffffff * 1664525 = ffe699f3 mod 2^32);
//   mix -> (1d7f8358, 320c594f, 0443dde2); xorshift -> (1d7f9e27, 320c6b43, 0443d9a1);
//   mix -> (3cc3de4a, c605f1cd, a4d284e3)
TEST(CloudNoise, Pcg3dHandVectors) {
  EXPECT_EQ(pcg3d({0, 0, 0}), (UVec3{0x9bafd7c6u, 0xa8e88a6bu, 0x3f15482cu}));
  EXPECT_EQ(pcg3d({1, 2, 3}), (UVec3{0xfa9f79a6u, 0x48f2f44cu, 0x596f5ab1u}));
  EXPECT_EQ(pcg3d({0xffffffffu, 0, 7}), (UVec3{0x3cc3de4au, 0xc605f1cdu, 0xa4d284e3u}));
  // One step of the hand computation checked on its own: the first LCG word.
  EXPECT_EQ(0u * 1664525u + 1013904223u, 0x3c6ef35fu);
}

TEST(CloudNoise, HashUnitAndWrap) {
  EXPECT_EQ(hashUnit(0), 0.0);
  EXPECT_EQ(hashUnit(255), 0.0);               // the low 8 bits are dropped
  EXPECT_EQ(hashUnit(256), std::ldexp(1.0, -24));
  EXPECT_EQ(hashUnit(0xffffffffu), 1.0 - std::ldexp(1.0, -24));
  EXPECT_EQ(wrapLattice(-1, 4), 3);
  EXPECT_EQ(wrapLattice(-9, 4), 3);
  EXPECT_EQ(wrapLattice(9, 4), 1);
  EXPECT_EQ(wrapLattice(4, 4), 0);
  EXPECT_EQ(wrapLattice(-123456789, 7), ((-123456789 % 7) + 7) % 7);
  // seed_offset = (seed, 2 seed, 3 seed) + S, mod 2^32.
  EXPECT_EQ(seedOffset(5, kSWorley), (UVec3{106, 221, 322}));
  EXPECT_EQ(seedOffset(0x80000000u, kSPerlin), (UVec3{0x80000000u, 0, 0x80000000u}));
}

TEST(CloudNoise, PerlinVanishesOnTheLatticeAndTiles) {
  const UVec3 so = seedOffset(3, kSPerlin);
  Rng rng(1, 0);
  double max_abs = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 lattice{std::floor(rng.uniform() * 20 - 10), std::floor(rng.uniform() * 20 - 10),
                       std::floor(rng.uniform() * 20 - 10)};
    EXPECT_EQ(perlin(lattice, 5, so), 0.0);
    const Vec3 x{rng.uniform() * 10, rng.uniform() * 10, rng.uniform() * 10};
    const double v = perlin(x, 5, so);
    max_abs = std::max(max_abs, std::abs(v));
    EXPECT_NEAR(perlin({x.x + 5, x.y, x.z}, 5, so), v, 1e-12);
    EXPECT_NEAR(perlin({x.x, x.y - 5, x.z}, 5, so), v, 1e-12);
    EXPECT_NEAR(perlin({x.x, x.y, x.z + 10}, 5, so), v, 1e-12);
  }
  EXPECT_LT(max_abs, 1.2);   // "range about [-1, 1]"
  EXPECT_GT(max_abs, 0.4);   // and not degenerate
  // One octave of the fBm is the noise itself.
  EXPECT_EQ(perlinFbm({1.3, 2.7, 0.5}, 4, 1, so), perlin({1.3, 2.7, 0.5}, 4, so));
}

TEST(CloudNoise, PerlinIsContinuousAcrossCellFaces) {
  const UVec3 so = seedOffset(0, kSPerlin);
  Rng rng(2, 0);
  for (int k = 0; k < 1000; ++k) {
    const double face = std::floor(rng.uniform() * 8);
    const double y = rng.uniform() * 8, z = rng.uniform() * 8;
    const double eps = 1e-9;
    // Gradients are at most sqrt(2) per unit: the jump over 2e-9 is below 1e-8 if continuous.
    EXPECT_NEAR(perlin({face - eps, y, z}, 8, so), perlin({face + eps, y, z}, 8, so), 1e-8);
    EXPECT_NEAR(perlin({y, face - eps, z}, 8, so), perlin({y, face + eps, z}, 8, so), 1e-8);
    EXPECT_NEAR(perlin({y, z, face - eps}, 8, so), perlin({y, z, face + eps}, 8, so), 1e-8);
  }
}

TEST(CloudNoise, WorleyRangePeriodAndFeaturePoints) {
  const UVec3 so = seedOffset(7, kSWorley);
  Rng rng(3, 0);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 x{rng.uniform() * 6, rng.uniform() * 6, rng.uniform() * 6};
    const double v = worley(x, 6, so);
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
    EXPECT_NEAR(worley({x.x - 6, x.y + 12, x.z + 6}, 6, so), v, 1e-12);
  }
  // At a feature point F1 = 0, so the value is exactly 1: the point of cell (2, -1, 3) (wrapped
  // to (2, 5, 3) for the hash) sits at the cell corner plus u(hash).
  const UVec3 h = latticeHash(2, -1, 3, 6, so);
  EXPECT_EQ(h, pcg3d({2 + so[0], 5 + so[1], 3 + so[2]}));
  EXPECT_EQ(worley({2 + hashUnit(h[0]), -1 + hashUnit(h[1]), 3 + hashUnit(h[2])}, 6, so), 1.0);
  // wfbm tiles the unit cube.
  const Vec3 x{0.23, 0.61, 0.87};
  EXPECT_NEAR(worleyFbm({x.x + 1, x.y - 1, x.z + 2}, 4, so), worleyFbm(x, 4, so), 1e-12);
}

TEST(CloudNoise, BakedVolumesHoldTheFunctionsAtTexelCentres) {
  const std::uint32_t seed = 11;
  const Volume3 base = bakeBaseNoise(seed, 2, 8);
  const Volume3 detail = bakeDetailNoise(seed, 2, 8);
  const Volume2 curl = bakeCurlNoise(seed, 2, 16);
  const Volume2 weather = bakeWeather(seed, 2, 16);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const Vec3 c{(i + 0.5) / 8, (j + 0.5) / 8, (k + 0.5) / 8};
        EXPECT_EQ(base.texel(i, j, k, 0), baseNoiseValue(c, seed));
        // The lookup at a texel centre returns the texel (weight exactly 0 or 1).
        EXPECT_NEAR(base.sample(c, 0), baseNoiseValue(c, seed), 1e-15);
        EXPECT_NEAR(detail.sample(c, 0), detailNoiseValue(c, seed), 1e-15);
      }
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const double u = (i + 0.5) / 16, v = (j + 0.5) / 16;
      const auto w = weatherValue(u, v, seed);
      const auto cn = curlNoiseValue(u, v, seed);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(weather.sample(u, v, c), w[static_cast<size_t>(c)], 1e-15);
        EXPECT_GE(w[static_cast<size_t>(c)], 0.0);
        EXPECT_LE(w[static_cast<size_t>(c)], 1.0);
      }
      EXPECT_NEAR(curl.sample(u, v, 0), cn[0], 1e-15);
      EXPECT_NEAR(curl.sample(u, v, 1), cn[1], 1e-15);
    }
}

TEST(CloudNoise, FullSizeBakeRanges) {
  // Section 4's sizes for the small volumes (the 128^3 base is covered by the field tests).
  const Volume3 detail = bakeDetailNoise(0, 0);
  const Volume2 weather = bakeWeather(0, 0);
  const Volume2 curl = bakeCurlNoise(0, 0);
  ASSERT_EQ(detail.n, 32);
  ASSERT_EQ(weather.n, 512);
  ASSERT_EQ(curl.n, 128);
  double dmin = 1e9, dmax = -1e9;
  for (double v : detail.values) {
    dmin = std::min(dmin, v);
    dmax = std::max(dmax, v);
  }
  EXPECT_GE(dmin, 0.0);
  EXPECT_LE(dmax, 1.0);
  EXPECT_GT(dmax - dmin, 0.3);  // a noise, not a constant
  for (int c = 0; c < 3; ++c) {
    double lo = 1e9, hi = -1e9;
    for (int j = 0; j < 512; j += 3)
      for (int i = 0; i < 512; i += 3) {
        lo = std::min(lo, weather.texel(i, j, c));
        hi = std::max(hi, weather.texel(i, j, c));
      }
    EXPECT_GE(lo, 0.0) << c;
    EXPECT_LE(hi, 1.0) << c;
    EXPECT_GT(hi - lo, 0.2) << c;
  }
  double cmax = 0;
  for (double v : curl.values) {
    ASSERT_TRUE(std::isfinite(v));
    cmax = std::max(cmax, std::abs(v));
  }
  EXPECT_GT(cmax, 0.01);
  EXPECT_LT(cmax, 2.0);  // |grad pfbm| <= ~4 * 3 per tile unit, / 32
}

TEST(CloudNoise, LinearLookupInterpolatesAndWraps) {
  // A synthetic volume with random texels: between two texel centres the lookup is the linear
  // blend; at u = 0 (half a texel before the first centre) it blends texel 0 with texel N - 1.
  Volume3 v;
  v.n = 4;
  v.channels = 1;
  Rng rng(4, 0);
  for (int k = 0; k < 64; ++k) v.values.push_back(rng.uniform());
  const double c1 = 1.5 / 4, c2 = 2.5 / 4, y = 0.5 / 4, z = 3.5 / 4;
  for (double f : {0.0, 0.25, 0.5, 0.9}) {
    const double u = c1 + f * (c2 - c1);
    EXPECT_NEAR(v.sample({u, y, z}, 0), (1 - f) * v.texel(1, 0, 3, 0) + f * v.texel(2, 0, 3, 0), 1e-14);
    EXPECT_NEAR(v.sample({u + 3, y - 2, z + 1}, 0), v.sample({u, y, z}, 0), 1e-14);  // GL_REPEAT
  }
  EXPECT_NEAR(v.sample({0.0, y, z}, 0), 0.5 * (v.texel(0, 0, 3, 0) + v.texel(3, 0, 3, 0)), 1e-14);
  const LinearTap t = linearTap(-0.01, 4);  // s = 0.99 * 4 - 0.5 = 3.46
  EXPECT_EQ(t.i0, 3);
  EXPECT_EQ(t.i1, 0);
  EXPECT_NEAR(t.w1, 0.46, 1e-12);
  // 2D: bilinear at the centre of four texels is their mean.
  Volume2 w;
  w.n = 2;
  w.channels = 1;
  w.values = {1, 2, 3, 4};
  EXPECT_NEAR(w.sample(0.5, 0.5, 0), 2.5, 1e-15);
  EXPECT_NEAR(w.sample(0.25, 0.75, 0), 3.0, 1e-15);  // the centre of texel (0, 1)
}

}  // namespace
}  // namespace sky::ref::clouds
