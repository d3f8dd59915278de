// Test helpers for core/math: error in ulps against a double reference, input generators.
// Tests may use <cmath> in double (core/ may not).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace rvp::math::test {

// Inputs per generator (dense grid and random bit patterns): 2 * kSweepHalf >= 10^6 per function
// on the host. The Cortex-A7 build runs under qemu-arm and may reduce it (tests/core/math/CMakeLists.txt).
#ifndef RVP_MATH_SWEEP_HALF
#define RVP_MATH_SWEEP_HALF 500000
#endif
inline constexpr std::uint32_t kSweepHalf = RVP_MATH_SWEEP_HALF;

// RVP_MATH_EXHAUSTIVE=1 in the environment turns the random part into an exhaustive walk over every
// float of the domain (minutes; used to measure the numbers quoted in the headers).
inline bool exhaustive() {
  const char* v = std::getenv("RVP_MATH_EXHAUSTIVE");
  return v != nullptr && v[0] == '1';
}

inline std::uint32_t bits(float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
inline float from_bits(std::uint32_t u) {
  float x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

// Spacing of floats in the binade of |v| (2^-149 for subnormals and 0).
inline double ulp_of(double v) {
  const double a = std::fabs(v);
  if (a < std::ldexp(1.0, -126)) return std::ldexp(1.0, -149);
  int e = 0;
  (void)std::frexp(a, &e);  // a = f * 2^e, f in [0.5, 1)
  return std::ldexp(1.0, e - 24);
}

// |got - ref| in ulps of the correctly rounded float of ref. Infinities must match exactly
// (overflow of the correctly rounded result); a NaN result for a non-NaN reference is infinite error.
inline double ulp_error(float got, double ref) {
  if (std::isnan(got)) return std::isnan(ref) ? 0.0 : std::numeric_limits<double>::infinity();
  const float rounded = static_cast<float>(ref);
  if (std::isinf(got) || std::isinf(rounded)) {
    return bits(got) == bits(rounded) ? 0.0 : std::numeric_limits<double>::infinity();
  }
  return std::fabs(static_cast<double>(got) - ref) / ulp_of(ref);
}

struct ErrorStats {
  double max_ulp = 0.0;
  float worst_x = 0.0f;
  float worst_y = 0.0f;
  std::uint64_t count = 0;

  void add(double err, float x, float y = 0.0f) {
    ++count;
    if (err > max_ulp) {
      max_ulp = err;
      worst_x = x;
      worst_y = y;
    }
  }
};

// Every float in [lo, hi] (lo < hi, same sign handled by bit order) when exhaustive, else kSweepHalf
// uniformly random bit patterns in that range (fixed seed), plus kSweepHalf grid points spaced evenly
// in value. fn(x) is called for each.
template <typename Fn>
void sweep_range(float lo, float hi, std::uint32_t seed, Fn&& fn) {
  const double dlo = lo;
  const double dhi = hi;
  for (std::uint32_t i = 0; i < kSweepHalf; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(kSweepHalf - 1);
    fn(static_cast<float>(dlo + (dhi - dlo) * t));
  }
  // Random bit patterns: one sign when the range does not straddle 0, else a random sign.
  const bool straddles = lo < 0.0f && hi > 0.0f;
  const std::uint32_t mag_a = bits(std::fabs(lo));
  const std::uint32_t mag_b = bits(std::fabs(hi));
  const std::uint32_t max_mag = std::max(mag_a, mag_b);
  const std::uint32_t min_mag = straddles ? 0u : std::min(mag_a, mag_b);
  const std::uint32_t sign = (!straddles && hi <= 0.0f) ? 0x80000000u : 0u;
  if (exhaustive()) {
    for (std::uint32_t m = min_mag;; ++m) {
      fn(from_bits(m | sign));
      if (straddles) fn(from_bits(m | 0x80000000u));
      if (m == max_mag) break;
    }
    return;
  }
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint32_t> mag(min_mag, max_mag);
  std::uint32_t done = 0;
  while (done < kSweepHalf) {
    const std::uint32_t m = mag(rng);
    const std::uint32_t s = straddles ? ((rng() & 1u) != 0u ? 0x80000000u : 0u) : sign;
    const float x = from_bits(m | s);
    if (!(x >= lo && x <= hi)) continue;
    fn(x);
    ++done;
  }
}

inline void report(const char* name, const ErrorStats& s) {
  std::printf("%-8s max %.4f ulp at x=%a (y=%a) over %llu inputs\n", name, s.max_ulp,
              static_cast<double>(s.worst_x), static_cast<double>(s.worst_y),
              static_cast<unsigned long long>(s.count));
}

// The one NaN every core/math function returns.
inline bool is_canonical_nan(float x) { return bits(x) == 0x7fc00000u; }

}  // namespace rvp::math::test
