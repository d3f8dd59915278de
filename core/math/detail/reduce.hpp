// Internal to core/math: error-free transforms and the Cody-Waite reduction by multiples of pi/2.
// Not part of the public API; include only from core/math/*.cpp.
//
// The reduction r = x - k*pi/2 uses pi/2 split into four parts of at most 11 significant bits
// (so k*part is exact for |k| < 2^13) plus a 24-bit tail: 68 bits of pi/2 in all. Every
// subtraction's rounding error is captured with two_sum, so (hi, lo) carries r to about 2^-48
// relative even when x lies close to a multiple of pi/2 (the closest float below 1e4 gives
// |r| ~ 2^-27). Requires |k| <= kMaxK.
#pragma once

#include <cstdint>

namespace rvp::math::detail {

struct FloatPair {
  float hi;
  float lo;
};

// s + err == a + b exactly (Knuth). 6 flops, valid for any finite a, b.
inline FloatPair two_sum(float a, float b) noexcept {
  const float s = a + b;
  const float bb = s - a;
  const float err = (a - (s - bb)) + (b - bb);
  return {s, err};
}

// pi/2 = kPio2Part1 + ... + kPio2Part5 + O(2^-79).
inline constexpr float kPio2Part1 = 0x1.92p+0f;
inline constexpr float kPio2Part2 = 0x1.fb4p-12f;
inline constexpr float kPio2Part3 = 0x1.444p-24f;
inline constexpr float kPio2Part4 = 0x1.68cp-39f;
inline constexpr float kPio2Part5 = 0x1.1a6264p-54f;
inline constexpr float kTwoOverPi = 0x1.45f306p-1f;
inline constexpr std::int32_t kMaxK = 8191;

// Nearest integer to x*2/pi (ties away from zero; an off-by-one near a half is harmless, the
// kernels cover |r| <= pi/4 + 2^-9). Requires |x| <= 1.2e4.
inline std::int32_t quadrant_count(float x) noexcept {
  const float q = x * kTwoOverPi;
  return static_cast<std::int32_t>(q + (q < 0.0f ? -0.5f : 0.5f));
}

// (hi, lo) with hi + lo = x - k*pi/2 to ~2^-48 relative, |lo| <= ulp(hi)/2. Requires |k| <= kMaxK.
inline FloatPair reduce_pio2(float x, std::int32_t k) noexcept {
  const float fk = static_cast<float>(k);
  float hi = x - fk * kPio2Part1;  // exact: k*part1 is exact and within a factor 2 of x
  float lo = 0.0f;
  FloatPair s = two_sum(hi, -(fk * kPio2Part2));
  hi = s.hi;
  lo += s.lo;
  s = two_sum(hi, -(fk * kPio2Part3));
  hi = s.hi;
  lo += s.lo;
  s = two_sum(hi, -(fk * kPio2Part4));
  hi = s.hi;
  lo += s.lo;
  lo -= fk * kPio2Part5;
  return two_sum(hi, lo);
}

}  // namespace rvp::math::detail
