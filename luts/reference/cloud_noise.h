#pragma once
// The cloud noise of docs/clouds.md sections 2-4, in double precision, written from the text (not
// from the shaders): the pcg3d hash, Perlin and Worley noise with their fBm sums, and the four
// baked volumes (base 128^3, detail 32^3, curl 128^2 x 2, weather 512^2 x 3) with the lookups
// the GPU's samplers perform (GL_LINEAR + GL_REPEAT, texel centres at (i + 0.5) / N).
//
// Only the hash is integer arithmetic and agrees bit for bit with the GPU; everything else agrees
// to float rounding and the GPU's 16F storage (the reference keeps its texels in double).
#include <array>
#include <compare>
#include <cstdint>
#include <vector>

#include "atmosphere.h"

namespace sky::ref::clouds {

using UVec3 = std::array<std::uint32_t, 3>;

// pcg3d (Jarzynski & Olano 2020), 32-bit unsigned arithmetic with wrap-around.
UVec3 pcg3d(UVec3 v);
// u(k) = (k >> 8) 2^-24: a hash word to [0, 1), exact in float and double.
double hashUnit(std::uint32_t k);
// wrap(i, P) = ((i mod P) + P) mod P, in [0, P) for any sign of i.
std::int64_t wrapLattice(std::int64_t i, std::int64_t period);

// The per-noise offsets S of section 2.
inline constexpr UVec3 kSPerlin{0, 0, 0};
inline constexpr UVec3 kSWorley{101, 211, 307};
inline constexpr UVec3 kSWeatherCoverage{401, 503, 601};
inline constexpr UVec3 kSWeatherType{701, 809, 907};
inline constexpr UVec3 kSWeatherDensity{1009, 1103, 1201};
inline constexpr UVec3 kSCurl{1301, 1409, 1511};

// seed_offset = (seed, 2 seed, 3 seed) + S, all mod 2^32.
UVec3 seedOffset(std::uint32_t seed, const UVec3& noise);
// hash(wrap(cell, P) + seed_offset): the hash of one lattice point.
UVec3 latticeHash(std::int64_t x, std::int64_t y, std::int64_t z, std::int64_t period, const UVec3& seed_offset);

// Noise primitives of section 3; x in lattice-cell units, period P in cells (>= 1).
double perlin(const Vec3& x, std::int64_t period, const UVec3& seed_offset);
double perlinFbm(const Vec3& x, std::int64_t period, int octaves, const UVec3& seed_offset);
double worley(const Vec3& x, std::int64_t period, const UVec3& seed_offset);
// wfbm(x, F) for x in the unit tile: 0.625 worley(F x, F) + 0.25 worley(2F x, 2F) + 0.125 worley(4F x, 4F).
double worleyFbm(const Vec3& x, std::int64_t frequency, const UVec3& seed_offset);

double saturate(double v);
double remap(double v, double a, double b, double c, double d);

// The texel values of section 4 at a unit-tile point x (the functions the volumes sample).
double baseNoiseValue(const Vec3& x, std::uint32_t seed);     // B(x)
double detailNoiseValue(const Vec3& x, std::uint32_t seed);   // D(x)
std::array<double, 2> curlNoiseValue(double x, double y, std::uint32_t seed);     // C(x, y)
std::array<double, 3> weatherValue(double x, double y, std::uint32_t seed);       // (r, g, b)

// A periodic 3D volume of n^3 texels with `channels` values each, texel (i, j, k) at the unit-tile
// point ((i, j, k) + 0.5) / n. sample() is GL_LINEAR + GL_REPEAT: u is in tile units (any real).
struct Volume3 {
  int n = 0, channels = 0;
  std::vector<double> values;  // ((k * n + j) * n + i) * channels + c
  double texel(int i, int j, int k, int c) const {
    return values[((static_cast<size_t>(k) * static_cast<size_t>(n) + static_cast<size_t>(j)) *
                       static_cast<size_t>(n) + static_cast<size_t>(i)) * static_cast<size_t>(channels) +
                  static_cast<size_t>(c)];
  }
  double sample(const Vec3& u, int c) const;
  double maxValue(int c) const;
};

// A periodic 2D image of n^2 texels, texel (i, j) at ((i, j) + 0.5) / n; bilinear with wrap.
struct Volume2 {
  int n = 0, channels = 0;
  std::vector<double> values;  // (j * n + i) * channels + c
  double texel(int i, int j, int c) const {
    return values[(static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i)) *
                      static_cast<size_t>(channels) + static_cast<size_t>(c)];
  }
  double sample(double u, double v, int c) const;
};

// The bilinear/trilinear footprint of a lookup along one axis: the two texels and the weight of
// the second, for tile coordinate u on an axis of n texels (centres at (i + 0.5) / n, wrapped).
struct LinearTap {
  int i0 = 0, i1 = 0;
  double w1 = 0;
};
LinearTap linearTap(double u, int n);

// The four volumes of section 4 for one seed (threads: 0 = all cores).
struct CloudVolumes {
  std::uint32_t seed = 0;
  Volume3 base;     // 128^3, B
  Volume3 detail;   // 32^3, D
  Volume2 curl;     // 128^2, (C_x, C_y)
  Volume2 weather;  // 512^2, (r, g, b) = (coverage, type, density); the unused a = 0 is not stored
};
inline constexpr int kBaseNoiseSize = 128, kDetailNoiseSize = 32, kCurlNoiseSize = 128, kWeatherSize = 512;

Volume3 bakeBaseNoise(std::uint32_t seed, int threads, int size = kBaseNoiseSize);
Volume3 bakeDetailNoise(std::uint32_t seed, int threads, int size = kDetailNoiseSize);
Volume2 bakeCurlNoise(std::uint32_t seed, int threads, int size = kCurlNoiseSize);
Volume2 bakeWeather(std::uint32_t seed, int threads, int size = kWeatherSize);
// Texels per axis of each volume; section 4's sizes by default (tests bake smaller ones: the
// density is defined at any size, texel centres (i + 0.5) / N).
struct VolumeSizes {
  int base = kBaseNoiseSize, detail = kDetailNoiseSize, curl = kCurlNoiseSize, weather = kWeatherSize;
  auto operator<=>(const VolumeSizes&) const = default;
};
CloudVolumes bakeCloudVolumes(std::uint32_t seed, int threads, const VolumeSizes& sizes = {});

}  // namespace sky::ref::clouds
