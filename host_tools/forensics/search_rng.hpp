// SearchRng: the random stream of the forensics searches (NSGA-II variation, random genomes):
// xoshiro256** seeded through splitmix64. Our own generator rather than <random>'s
// distributions, whose algorithms are implementation-defined, so a seed gives the same search on
// every standard library. Not thread-safe: one instance per search, used on one thread. Host only.
// Complexity O(1) per draw; no allocation.
#pragma once
#include <cstddef>
#include <cstdint>

namespace rvp::forensics {

class SearchRng {
 public:
  explicit SearchRng(uint64_t seed) noexcept {
    uint64_t x = seed;
    for (uint64_t& s : s_) s = splitmix(x);
  }

  uint64_t next() noexcept {
    const uint64_t result = rotl(s_[1] * 5u, 7) * 9u;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Uniform integer in [0, n); n > 0. Multiply-shift (bias < n / 2^64, irrelevant here).
  size_t below(size_t n) noexcept {
    return static_cast<size_t>((static_cast<unsigned __int128>(next()) * n) >> 64);
  }

 private:
  static uint64_t rotl(uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
  static uint64_t splitmix(uint64_t& x) noexcept {
    x += 0x9E3779B97F4A7C15ull;
    uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint64_t s_[4];
};

}  // namespace rvp::forensics
