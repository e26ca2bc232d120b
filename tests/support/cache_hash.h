#pragma once
// FNV-1a (64 bit) of a cache key: the file names of the on-disk reference caches.
#include <cstdint>
#include <string>

namespace sky::test {

inline std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace sky::test
