// Deterministic float32 basics: constants, IEEE bit classification, sqrt, fabs, copysign, constrain,
// exact fmod and wrap_pi.
//
// Everything here is either exact (fabs, copysign, constrain, fmod) or a single correctly rounded
// IEEE operation (sqrt), so results are bit-identical on x86-64, Cortex-A7 and Cortex-M4F
// (DESIGN.md §5). Classification uses bit tests, never <cmath>, so it is also immune to
// -ffast-math style assumptions.
//
// NaN policy for the whole of core/math: a function that returns NaN returns exactly kQuietNaN
// (bit pattern 0x7fc00000), whatever NaN came in. Run-time generated NaNs differ in sign between
// x86 (0xffc00000) and ARM (0x7fc00000); returning one constant keeps the outputs bit-identical.
//
// Callable from: anywhere (ISR, control loop, writer, host). No state, no allocation, no OS,
// never blocks.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace rvp::math {

// ---- constants (float32 nearest to the real value unless named _hi/_lo) --------------------------
inline constexpr float kPi = 3.14159274101257324e+00f;       // 0x40490fdb, above the real pi
inline constexpr float kTwoPi = 6.28318548202514648e+00f;    // 0x40c90fdb
inline constexpr float kHalfPi = 1.57079637050628662e+00f;   // 0x3fc90fdb
inline constexpr float kQuarterPi = 7.85398185253143311e-01f;
inline constexpr float kDegToRad = kPi / 180.0f;
inline constexpr float kRadToDeg = 180.0f / kPi;
inline constexpr float kSqrt2 = 1.41421353816986084e+00f;

inline constexpr std::uint32_t kQuietNaNBits = 0x7fc00000u;
inline constexpr std::uint32_t kPosInfBits = 0x7f800000u;

// ---- bit access ----------------------------------------------------------------------------------
inline std::uint32_t float_bits(float x) noexcept {
  std::uint32_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
inline float float_from_bits(std::uint32_t u) noexcept {
  float x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

// The canonical NaN every core/math function returns. Complexity O(1) / Allocates no.
inline float quiet_nan() noexcept { return float_from_bits(kQuietNaNBits); }
inline float infinity() noexcept { return float_from_bits(kPosInfBits); }

// ---- classification (bit tests) --------------------------------------------------------------------
inline bool is_nan(float x) noexcept { return (float_bits(x) & 0x7fffffffu) > kPosInfBits; }
inline bool is_inf(float x) noexcept { return (float_bits(x) & 0x7fffffffu) == kPosInfBits; }
inline bool is_finite(float x) noexcept { return (float_bits(x) & 0x7fffffffu) < kPosInfBits; }
// True for +0 and -0.
inline bool is_zero(float x) noexcept { return (float_bits(x) & 0x7fffffffu) == 0u; }
// True when the sign bit is set (also for -0 and negative NaNs).
inline bool sign_bit(float x) noexcept { return (float_bits(x) >> 31) != 0u; }

// ---- exact helpers -------------------------------------------------------------------------------
// |x| by clearing the sign bit (NaN in -> kQuietNaN out, per the NaN policy). Exact.
inline float fabs(float x) noexcept {
  if (is_nan(x)) return quiet_nan();
  return float_from_bits(float_bits(x) & 0x7fffffffu);
}

// Magnitude of mag with the sign of sgn. Exact, bit operations only (a NaN mag keeps its payload).
inline float copysign(float mag, float sgn) noexcept {
  return float_from_bits((float_bits(mag) & 0x7fffffffu) | (float_bits(sgn) & 0x80000000u));
}

// Correctly rounded IEEE square root (one vsqrt.f32 / sqrtss; the build uses -fno-math-errno so
// GCC emits no libm call). sqrt(-0) = -0, sqrt(+inf) = +inf, x < 0 or NaN -> kQuietNaN.
// Error: 0.5 ulp (correct rounding). Complexity O(1) / Allocates no / Callable from anywhere.
inline float sqrt(float x) noexcept {
  if (is_nan(x) || x < 0.0f) return quiet_nan();
  return __builtin_sqrtf(x);
}

// x*x. Exact rounding of one multiply.
inline constexpr float sq(float x) noexcept { return x * x; }

// Clamp amt to [low, high] (low <= high is a precondition). Follows ArduPilot's constrain_float:
// a NaN amt returns the midpoint (low + high) / 2 so that a NaN never propagates into a controller
// output. Exact (apart from the midpoint's one rounding). Complexity O(1) / Allocates no.
inline float constrain(float amt, float low, float high) noexcept {
  if (is_nan(amt)) return 0.5f * (low + high);
  if (amt < low) return low;
  if (amt > high) return high;
  return amt;
}

// Integer version (same argument order), for rates, counters, PWM values.
template <typename T, typename = std::enable_if_t<std::is_integral_v<T>>>
inline constexpr T constrain(T amt, T low, T high) noexcept {
  return amt < low ? low : (amt > high ? high : amt);
}

inline constexpr float radians(float deg) noexcept { return deg * kDegToRad; }
inline constexpr float degrees(float rad) noexcept { return rad * kRadToDeg; }

// IEEE remainder of truncating division: x - n*y with n = trunc(x/y), computed EXACTLY (the
// result is always representable), sign of x. fmod(x, +-inf) = x for finite x;
// fmod(inf, y), fmod(x, 0) and NaN inputs -> kQuietNaN.
// Complexity: O(1), at most ~280 exact subtract/halve steps (exponent difference of x and y).
// Allocates no / Callable from anywhere.
float fmod(float x, float y) noexcept;

// Angle wrapped to (-pi, pi] (in float: (-kPi, kPi]); x already in that interval is returned
// unchanged. For |x| <= kWrapPiAccurateMax the result is x - 2*pi*n with the multiple of 2*pi
// subtracted using a 68-bit pi (measured max error 0.61 ulp of the exact x - 2*pi*n on 10^6 inputs);
// beyond it the reduction is an exact fmod by the float kTwoPi (deterministic, finite, but off
// by ~|x| * 2.8e-8 rad: at those magnitudes the input's own ulp is >= 1e-3 rad).
// inf and NaN -> kQuietNaN. Complexity O(1) / Allocates no / Callable from anywhere.
inline constexpr float kWrapPiAccurateMax = 1.0e4f;
float wrap_pi(float x) noexcept;

// Angle wrapped to [0, 2*pi) (float: [0, kTwoPi)). Same accuracy as wrap_pi.
float wrap_2pi(float x) noexcept;

}  // namespace rvp::math
