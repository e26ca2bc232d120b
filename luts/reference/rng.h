#pragma once
// Seedable, splittable random numbers for the Monte Carlo estimators: xoshiro256++ (Blackman &
// Vigna 2019, period 2^256 - 1) whose state is filled by SplitMix64 from (seed, stream). Every
// path (or sample) gets its own stream index, so an estimate depends only on the seed and the
// sample count, never on how samples are split across threads.
#include <cstdint>

namespace sky::ref {

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) {
    // SplitMix64 over a key mixing both words; distinct (seed, stream) pairs give unrelated
    // states (SplitMix64 is a bijective finaliser of a Weyl sequence).
    std::uint64_t x = seed ^ (stream * 0xD1B54A32D192ED03ull + 0x8CB92BA72F3D8DD7ull);
    for (std::uint64_t& w : s_) w = splitMix64(x);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitMix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
};

}  // namespace sky::ref
