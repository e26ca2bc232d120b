#pragma once
// Small pieces shared by the Monte Carlo estimators (slab and spherical path tracers): vector
// algebra on Vec3, direction sampling, the per-collision survival + Russian-roulette step, the
// running tally that gives a mean and its standard error, and a deterministic parallel driver.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>
#include <functional>
#include <numbers>
#include <thread>
#include <vector>

#include "atmosphere.h"
#include "rng.h"

namespace sky::ref::mc {

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalize(const Vec3& a) { return (1 / length(a)) * a; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Orthonormal basis around unit n (Duff et al. 2017, branchless, no normalisation needed).
inline void basis(const Vec3& n, Vec3& t, Vec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = {1 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

// The unit direction at angle acos(cos_theta) from unit `axis`, azimuth phi about it.
inline Vec3 rotateAbout(const Vec3& axis, double cos_theta, double phi) {
  Vec3 t, b;
  basis(axis, t, b);
  const double sin_theta = std::sqrt(std::max(0.0, 1 - cos_theta * cos_theta));
  return normalize(sin_theta * std::cos(phi) * t + sin_theta * std::sin(phi) * b +
                   cos_theta * axis);
}

// Uniform direction in the cone of half-angle alpha about `axis`: cos theta uniform in
// [cos alpha, 1]; pdf = 1 / (2 pi (1 - cos alpha)) per steradian.
inline Vec3 sampleCone(const Vec3& axis, double cos_alpha, double u1, double u2) {
  return rotateAbout(axis, 1 - u1 * (1 - cos_alpha), 2 * std::numbers::pi * u2);
}

// Cosine-weighted hemisphere about n: pdf = cos / pi, so a Lambertian BRDF a/pi times cos over
// the pdf is the albedo a.
inline Vec3 sampleCosineHemisphere(const Vec3& n, double u1, double u2) {
  return rotateAbout(n, std::sqrt(1 - u1), 2 * std::numbers::pi * u2);
}

// Russian roulette on the path throughput: below `threshold` a path survives with probability
// w / threshold and then carries `threshold`, so the expectation of the weight is unchanged
// (unbiased) and no path is cut by a fixed depth. Returns false when the path is terminated.
inline bool russianRoulette(double& weight, double threshold, Rng& rng) {
  if (weight >= threshold) return true;
  if (weight <= 0) return false;
  if (rng.uniform() * threshold < weight) {
    weight = threshold;
    return true;
  }
  return false;
}

// Running sums of per-path contributions for C channels: mean = S1/n, standard error of the
// mean = sqrt((S2/n - mean^2) / (n - 1)).
struct Tally {
  std::vector<double> s1, s2;
  long n = 0;
  explicit Tally(size_t channels = 0) : s1(channels, 0.0), s2(channels, 0.0) {}
  void add(size_t c, double x) {
    s1[c] += x;
    s2[c] += x * x;
  }
  void merge(const Tally& o) {
    for (size_t c = 0; c < s1.size(); ++c) {
      s1[c] += o.s1[c];
      s2[c] += o.s2[c];
    }
    n += o.n;
  }
  double mean(size_t c) const { return n > 0 ? s1[c] / double(n) : 0.0; }
  double stdError(size_t c) const {
    if (n < 2) return 0;
    const double m = mean(c);
    return std::sqrt(std::max(0.0, s2[c] / double(n) - m * m) / double(n - 1));
  }
};

// Runs `paths` independent paths in fixed chunks of `chunk` path indices. Each chunk has its own
// tally, filled by `body(first_index, end_index, tally)`, and chunks are merged in index order,
// so the result depends on the seed and the path count only, not on the thread count. After
// every round of `round_chunks` chunks `done(total)` may stop early (a deterministic decision,
// since it sees the same merged tallies for any thread count). Returns the merged tally.
inline Tally runChunked(long paths, long chunk, int threads, size_t channels,
                        const std::function<void(long, long, Tally&)>& body,
                        const std::function<bool(const Tally&)>& done, long round_chunks = 64) {
  Tally total(channels);
  const long n_chunks = (paths + chunk - 1) / chunk;
  const int n_threads = std::max(1, threads);
  for (long round_begin = 0; round_begin < n_chunks; round_begin += round_chunks) {
    const long round_end = std::min(n_chunks, round_begin + round_chunks);
    std::vector<Tally> tallies(static_cast<size_t>(round_end - round_begin), Tally(channels));
    std::atomic<long> next{round_begin};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto worker = [&] {
      try {
        for (long c = next++; c < round_end; c = next++) {
          const long first = c * chunk, last = std::min(paths, first + chunk);
          Tally& t = tallies[static_cast<size_t>(c - round_begin)];
          body(first, last, t);
          t.n = last - first;
        }
      } catch (...) {  // an exception must not escape a std::thread: hand it to the caller
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = round_end;
      }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < n_threads; ++i) pool.emplace_back(worker);
    worker();
    for (std::thread& th : pool) th.join();
    if (error) std::rethrow_exception(error);
    for (const Tally& t : tallies) total.merge(t);
    if (done && done(total)) break;
  }
  return total;
}

}  // namespace sky::ref::mc
