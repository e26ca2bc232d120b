#include "cloud_noise.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "parallel.h"

namespace sky::ref::clouds {

UVec3 pcg3d(UVec3 v) {
  // Section 2, literally; unsigned arithmetic wraps mod 2^32 by the language rules.
  for (auto& c : v) c = c * 1664525u + 1013904223u;
  v[0] += v[1] * v[2];
  v[1] += v[2] * v[0];
  v[2] += v[0] * v[1];
  for (auto& c : v) c ^= c >> 16u;
  v[0] += v[1] * v[2];
  v[1] += v[2] * v[0];
  v[2] += v[0] * v[1];
  return v;
}

double hashUnit(std::uint32_t k) { return static_cast<double>(k >> 8) * 0x1.0p-24; }

std::int64_t wrapLattice(std::int64_t i, std::int64_t period) {
  // The lattice points of a lookup are within a period of the tile: branches, not divisions
  // (the bake evaluates ~1000 of these per texel).
  if (i >= 0 && i < period) return i;
  if (i < 0 && i >= -period) return i + period;
  if (i >= period && i < 2 * period) return i - period;
  return ((i % period) + period) % period;
}

UVec3 seedOffset(std::uint32_t seed, const UVec3& noise) {
  return {seed + noise[0], 2u * seed + noise[1], 3u * seed + noise[2]};
}

UVec3 latticeHash(std::int64_t x, std::int64_t y, std::int64_t z, std::int64_t period, const UVec3& so) {
  return pcg3d({static_cast<std::uint32_t>(wrapLattice(x, period)) + so[0],
                static_cast<std::uint32_t>(wrapLattice(y, period)) + so[1],
                static_cast<std::uint32_t>(wrapLattice(z, period)) + so[2]});
}

namespace {

// The 12 edge gradients in the order of section 3.
constexpr double kGradients[12][3] = {{1, 1, 0},  {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1},  {-1, 0, 1},
                                      {1, 0, -1}, {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};

// Quintic fade w(t) = t^3 (t (6 t - 15) + 10): C2 across cell faces.
double fade(double t) { return t * t * t * (t * (6 * t - 15) + 10); }
double lerp(double a, double b, double t) { return a + (b - a) * t; }

void requirePeriod(std::int64_t period, const char* what) {
  if (period < 1) throw std::invalid_argument(std::string(what) + ": period must be >= 1");
}

}  // namespace

double perlin(const Vec3& x, std::int64_t period, const UVec3& so) {
  requirePeriod(period, "perlin");
  const double fx = std::floor(x.x), fy = std::floor(x.y), fz = std::floor(x.z);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy), iz = static_cast<std::int64_t>(fz);
  const double f[3] = {x.x - fx, x.y - fy, x.z - fz};
  double corner[2][2][2];
  for (int kz = 0; kz < 2; ++kz)
    for (int ky = 0; ky < 2; ++ky)
      for (int kx = 0; kx < 2; ++kx) {
        const UVec3 h = latticeHash(ix + kx, iy + ky, iz + kz, period, so);
        const double* g = kGradients[h[0] % 12u];
        corner[kz][ky][kx] = g[0] * (f[0] - kx) + g[1] * (f[1] - ky) + g[2] * (f[2] - kz);
      }
  const double wx = fade(f[0]), wy = fade(f[1]), wz = fade(f[2]);
  const double y0 = lerp(lerp(corner[0][0][0], corner[0][0][1], wx), lerp(corner[0][1][0], corner[0][1][1], wx), wy);
  const double y1 = lerp(lerp(corner[1][0][0], corner[1][0][1], wx), lerp(corner[1][1][0], corner[1][1][1], wx), wy);
  return lerp(y0, y1, wz);
}

double perlinFbm(const Vec3& x, std::int64_t period, int octaves, const UVec3& so) {
  double sum = 0, norm = 0, amp = 1, freq = 1;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * perlin({freq * x.x, freq * x.y, freq * x.z}, period << o, so);
    norm += amp;
    amp *= 0.5;
    freq *= 2;
  }
  return sum / norm;
}

double worley(const Vec3& x, std::int64_t period, const UVec3& so) {
  requirePeriod(period, "worley");
  const double fx = std::floor(x.x), fy = std::floor(x.y), fz = std::floor(x.z);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy), iz = static_cast<std::int64_t>(fz);
  const double f[3] = {x.x - fx, x.y - fy, x.z - fz};
  // Squared distance from x to cell offset -1 / 0 / +1 along an axis: a lower bound on the
  // distance to that cell's feature point, so cells that cannot beat the best are not hashed
  // (the centre cell first; this changes nothing in the result, only the cost).
  double gap2[3][3];
  for (int a = 0; a < 3; ++a) {
    gap2[a][0] = f[a] * f[a];
    gap2[a][1] = 0;
    gap2[a][2] = (1 - f[a]) * (1 - f[a]);
  }
  double best2 = 1e300;
  static constexpr int kOrder[3] = {0, -1, 1};
  for (int dz : kOrder)
    for (int dy : kOrder)
      for (int dx : kOrder) {
        if (gap2[0][dx + 1] + gap2[1][dy + 1] + gap2[2][dz + 1] >= best2) continue;
        // Feature point of cell j at j + u(hash(wrap(j))): the cell index itself is not wrapped,
        // so distances are measured in the unwrapped lattice and the noise tiles with period P.
        const std::int64_t jx = ix + dx, jy = iy + dy, jz = iz + dz;
        const UVec3 h = latticeHash(jx, jy, jz, period, so);
        const double px = static_cast<double>(jx) + hashUnit(h[0]) - x.x;
        const double py = static_cast<double>(jy) + hashUnit(h[1]) - x.y;
        const double pz = static_cast<double>(jz) + hashUnit(h[2]) - x.z;
        best2 = std::min(best2, px * px + py * py + pz * pz);
      }
  return saturate(1 - std::sqrt(best2));
}

double worleyFbm(const Vec3& x, std::int64_t f, const UVec3& so) {
  auto at = [&](std::int64_t k) {
    const double s = static_cast<double>(k);
    return worley({s * x.x, s * x.y, s * x.z}, k, so);
  };
  return 0.625 * at(f) + 0.25 * at(2 * f) + 0.125 * at(4 * f);
}

double saturate(double v) { return std::clamp(v, 0.0, 1.0); }
double remap(double v, double a, double b, double c, double d) { return c + (v - a) * (d - c) / (b - a); }

double baseNoiseValue(const Vec3& x, std::uint32_t seed) {
  const UVec3 sp = seedOffset(seed, kSPerlin), sw = seedOffset(seed, kSWorley);
  const double p01 = saturate(0.5 + 0.5 * perlinFbm({4 * x.x, 4 * x.y, 4 * x.z}, 4, 5, sp));
  // wfbm(x, 4), wfbm(x, 8) and wfbm(x, 16) share octaves: worley at F = 4, 8, 16, 32, 64 once each.
  double w[5];
  for (int k = 0; k < 5; ++k) {
    const std::int64_t f = std::int64_t{4} << k;
    const double s = static_cast<double>(f);
    w[k] = worley({s * x.x, s * x.y, s * x.z}, f, sw);
  }
  auto wfbm = [&](int k) { return 0.625 * w[k] + 0.25 * w[k + 1] + 0.125 * w[k + 2]; };
  const double w4 = wfbm(0);
  const double pw = saturate(remap(p01, w4 - 1, 1, 0, 1));
  const double lf = 0.625 * w4 + 0.25 * wfbm(1) + 0.125 * wfbm(2);
  return saturate(remap(pw, lf - 1, 1, 0, 1));
}

double detailNoiseValue(const Vec3& x, std::uint32_t seed) {
  const UVec3 sw = seedOffset(seed, kSWorley);
  return 0.625 * worleyFbm(x, 2, sw) + 0.25 * worleyFbm(x, 4, sw) + 0.125 * worleyFbm(x, 8, sw);
}

std::array<double, 2> curlNoiseValue(double x, double y, std::uint32_t seed) {
  const UVec3 sc = seedOffset(seed, kSCurl);
  auto psi = [&](double a, double b) { return perlinFbm({4 * a, 4 * b, 0.5}, 4, 3, sc); };
  // Central differences with the step 1/128 of section 4 (fixed, whatever the bake size).
  constexpr double h = 1.0 / 128.0;
  const double dpsi_dx = (psi(x + h, y) - psi(x - h, y)) / (2 * h);
  const double dpsi_dy = (psi(x, y + h) - psi(x, y - h)) / (2 * h);
  return {dpsi_dy / 32, -dpsi_dx / 32};
}

std::array<double, 3> weatherValue(double x, double y, std::uint32_t seed) {
  const double r = saturate(0.5 + 0.5 * perlinFbm({6 * x, 6 * y, 0.5}, 6, 4, seedOffset(seed, kSWeatherCoverage)));
  const double g = saturate(0.5 + 0.7 * perlinFbm({3 * x, 3 * y, 0.5}, 3, 2, seedOffset(seed, kSWeatherType)));
  const double b = saturate(0.75 + 0.5 * perlinFbm({4 * x, 4 * y, 0.5}, 4, 3, seedOffset(seed, kSWeatherDensity)));
  return {r, g, b};
}

LinearTap linearTap(double u, int n) {
  // GL_LINEAR: s = u n - 0.5, texels floor(s) and floor(s) + 1, weight fract(s); GL_REPEAT wraps
  // the indices. u is first reduced to [0, 1) so a large q loses no precision in u n.
  const double uf = u - std::floor(u);
  const double s = uf * n - 0.5;
  const double fs = std::floor(s);
  LinearTap t;
  t.w1 = s - fs;
  const auto i = static_cast<std::int64_t>(fs);
  t.i0 = static_cast<int>(wrapLattice(i, n));
  t.i1 = static_cast<int>(wrapLattice(i + 1, n));
  return t;
}

double Volume3::sample(const Vec3& u, int c) const {
  const LinearTap tx = linearTap(u.x, n), ty = linearTap(u.y, n), tz = linearTap(u.z, n);
  auto row = [&](int j, int k) { return lerp(texel(tx.i0, j, k, c), texel(tx.i1, j, k, c), tx.w1); };
  const double z0 = lerp(row(ty.i0, tz.i0), row(ty.i1, tz.i0), ty.w1);
  const double z1 = lerp(row(ty.i0, tz.i1), row(ty.i1, tz.i1), ty.w1);
  return lerp(z0, z1, tz.w1);
}

double Volume3::maxValue(int c) const {
  double m = -1e300;
  for (size_t i = static_cast<size_t>(c); i < values.size(); i += static_cast<size_t>(channels))
    m = std::max(m, values[i]);
  return m;
}

double Volume2::sample(double u, double v, int c) const {
  const LinearTap tx = linearTap(u, n), ty = linearTap(v, n);
  return lerp(lerp(texel(tx.i0, ty.i0, c), texel(tx.i1, ty.i0, c), tx.w1),
              lerp(texel(tx.i0, ty.i1, c), texel(tx.i1, ty.i1, c), tx.w1), ty.w1);
}

namespace {

double centre(int i, int n) { return (i + 0.5) / n; }

template <class F>
Volume3 bake3(int n, int channels, int threads, F&& value) {
  Volume3 v;
  v.n = n;
  v.channels = channels;
  const size_t nn = static_cast<size_t>(n);
  v.values.assign(nn * nn * nn * static_cast<size_t>(channels), 0.0);
  // One z slice per work item: texels are independent, so the result does not depend on threads.
  parallelFor(nn, threads, [&](size_t k) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = value(Vec3{centre(i, n), centre(j, n), centre(static_cast<int>(k), n)});
        v.values[((k * nn + static_cast<size_t>(j)) * nn + static_cast<size_t>(i)) * static_cast<size_t>(channels)] = x;
      }
  });
  return v;
}

template <int C, class F>
Volume2 bake2(int n, int threads, F&& value) {
  Volume2 v;
  v.n = n;
  v.channels = C;
  const size_t nn = static_cast<size_t>(n);
  v.values.assign(nn * nn * C, 0.0);
  parallelFor(nn, threads, [&](size_t j) {
    for (int i = 0; i < n; ++i) {
      const std::array<double, C> x = value(centre(i, n), centre(static_cast<int>(j), n));
      for (int c = 0; c < C; ++c) v.values[(j * nn + static_cast<size_t>(i)) * C + static_cast<size_t>(c)] = x[static_cast<size_t>(c)];
    }
  });
  return v;
}

}  // namespace

Volume3 bakeBaseNoise(std::uint32_t seed, int threads, int size) {
  return bake3(size, 1, threads, [&](const Vec3& x) { return baseNoiseValue(x, seed); });
}

Volume3 bakeDetailNoise(std::uint32_t seed, int threads, int size) {
  return bake3(size, 1, threads, [&](const Vec3& x) { return detailNoiseValue(x, seed); });
}

Volume2 bakeCurlNoise(std::uint32_t seed, int threads, int size) {
  return bake2<2>(size, threads, [&](double x, double y) { return curlNoiseValue(x, y, seed); });
}

Volume2 bakeWeather(std::uint32_t seed, int threads, int size) {
  return bake2<3>(size, threads, [&](double x, double y) { return weatherValue(x, y, seed); });
}

CloudVolumes bakeCloudVolumes(std::uint32_t seed, int threads, const VolumeSizes& sizes) {
  for (int n : {sizes.base, sizes.detail, sizes.curl, sizes.weather})
    if (n < 1 || n > 1024) throw std::invalid_argument("cloud volume sizes must be in [1, 1024] texels per axis");
  CloudVolumes v;
  v.seed = seed;
  v.base = bakeBaseNoise(seed, threads, sizes.base);
  v.detail = bakeDetailNoise(seed, threads, sizes.detail);
  v.curl = bakeCurlNoise(seed, threads, sizes.curl);
  v.weather = bakeWeather(seed, threads, sizes.weather);
  return v;
}

}  // namespace sky::ref::clouds
