#include "clouds/cloud_blue_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace sky {
namespace {

// Energy of every texel from the ones of a binary pattern: E(p) = sum_q g(p - q) over the ones
// q, g(d) = exp(-|d|^2 / (2 sigma^2)) on the torus. Kept incrementally (add/remove one point).
class EnergyField {
 public:
  explicit EnergyField(int n) : n_(n), kernel_(static_cast<size_t>(n) * n), energy_(kernel_.size(), 0.0) {
    constexpr double kSigma = 1.5;
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const int dx = std::min(x, n - x), dy = std::min(y, n - y);
        kernel_[static_cast<size_t>(y) * n + x] = std::exp(-(dx * dx + dy * dy) / (2.0 * kSigma * kSigma));
      }
    }
  }
  void update(int p, double sign) {
    const int px = p % n_, py = p / n_;
    for (int y = 0; y < n_; ++y) {
      const int ky = y >= py ? y - py : y - py + n_;
      const double* k = &kernel_[static_cast<size_t>(ky) * n_];
      double* e = &energy_[static_cast<size_t>(y) * n_];
      for (int x = 0; x < n_; ++x) e[x] += sign * k[x >= px ? x - px : x - px + n_];
    }
  }
  // The tightest cluster (highest energy among ones) or the largest void (lowest among zeros).
  int extreme(const std::vector<char>& pattern, bool ones) const {
    size_t best = energy_.size();
    for (size_t i = 0; i < energy_.size(); ++i) {
      if ((pattern[i] != 0) != ones) continue;
      if (best == energy_.size() || (ones ? energy_[i] > energy_[best] : energy_[i] < energy_[best])) best = i;
    }
    if (best == energy_.size()) throw std::logic_error("void-and-cluster: no texel of the kind asked for");
    return static_cast<int>(best);
  }

 private:
  int n_;
  std::vector<double> kernel_, energy_;
};

}  // namespace

std::vector<int> voidAndClusterRanks(int n) {
  const int total = n * n;
  // Initial binary pattern: 10% ones at LCG positions (Numerical Recipes' constants).
  std::vector<char> pattern(static_cast<size_t>(total), 0);
  std::uint32_t state = 12345u;
  int ones = 0;
  while (ones < total / 10) {
    state = state * 1664525u + 1013904223u;
    const size_t i = (state >> 8) % static_cast<std::uint32_t>(total);
    if (!pattern[i]) {
      pattern[i] = 1;
      ++ones;
    }
  }
  EnergyField field(n);
  for (int i = 0; i < total; ++i) {
    if (pattern[static_cast<size_t>(i)]) field.update(i, 1.0);
  }
  // Relax it: move the tightest cluster's point into the largest void until that is where it
  // came from.
  for (int iter = 0; iter < 10 * total; ++iter) {
    const int cluster = field.extreme(pattern, true);
    pattern[static_cast<size_t>(cluster)] = 0;
    field.update(cluster, -1.0);
    const int hole = field.extreme(pattern, false);
    pattern[static_cast<size_t>(hole)] = 1;
    field.update(hole, 1.0);
    if (hole == cluster) break;
  }
  std::vector<int> rank(static_cast<size_t>(total), -1);
  // Phase 1: rank the initial pattern's points from the last (removing tightest clusters).
  {
    std::vector<char> p = pattern;
    EnergyField f = field;
    for (int r = ones - 1; r >= 0; --r) {
      const int cluster = f.extreme(p, true);
      p[static_cast<size_t>(cluster)] = 0;
      f.update(cluster, -1.0);
      rank[static_cast<size_t>(cluster)] = r;
    }
  }
  // Phases 2 and 3: fill the largest void with the next rank. (Ulichney's phase 3, the tightest
  // cluster of zeros, picks the same texel: on the torus the zeros' energy is the constant
  // sum of g minus the ones' energy.)
  for (int r = ones; r < total; ++r) {
    const int hole = field.extreme(pattern, false);
    pattern[static_cast<size_t>(hole)] = 1;
    field.update(hole, 1.0);
    rank[static_cast<size_t>(hole)] = r;
  }
  return rank;
}

gl::Texture makeCloudBlueNoise() {
  const int n = kCloudBlueNoiseSize;
  static const std::vector<int> rank = voidAndClusterRanks(n);  // ~0.1 s of CPU: once per process
  std::vector<float> texels(rank.size());
  for (size_t i = 0; i < rank.size(); ++i) {
    texels[i] = static_cast<float>((rank[i] + 0.5) / static_cast<double>(rank.size()));
  }
  gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, GL_R32F, n, n);
  glTextureSubImage2D(t.id(), 0, 0, 0, n, n, GL_RED, GL_FLOAT, texels.data());
  glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  return t;
}

}  // namespace sky
