// math_shim: the handful of deterministic float32 functions core/control needs (sin, cos, sincos,
// atan, atan2, asin, acos, sqrt, wrap_pi, constrain), in namespace rvp::core::cm.
//
// Why a shim: core/math (rvp::math) is being written in parallel. Until it provides these, the
// bodies below are our own polynomial evaluations using only + - * / and sqrt (correctly rounded
// IEEE ops, so results are bit-identical on x86-64, Cortex-A7 and Cortex-M4F with
// -ffp-contract=off; DESIGN.md §5). NEVER call libm transcendentals (std::sin, sinf, atan2f...) in
// core. When rvp::math has them, these wrappers forward to rvp::math and callers do not change.
//
// Accuracy: |error| <= ~3e-7 absolute for sin/cos with |x| <= 1e4 rad, ~2e-7 rad for atan/atan2.
// Complexity O(1) / Allocates no / Callable from anywhere (ISR, control loop, host).
#pragma once

#include <cstdint>

namespace rvp::core::cm {

inline constexpr float kPi = 3.14159274101257324e+00f;
inline constexpr float kTwoPi = 6.28318548202514648e+00f;
inline constexpr float kHalfPi = 1.57079637050628662e+00f;
inline constexpr float kQuarterPi = 7.85398185253143311e-01f;
inline constexpr float kDegToRad = kPi / 180.0f;
inline constexpr float kRadToDeg = 180.0f / kPi;
inline constexpr float kGravity_mps2 = 9.80665f;

// NaN test by bits (no <cmath>, no -Wfloat-equal).
inline bool is_nan(float x) noexcept {
  std::uint32_t u;
  __builtin_memcpy(&u, &x, sizeof u);
  return (u & 0x7fffffffu) > 0x7f800000u;
}
inline bool is_finite(float x) noexcept {
  std::uint32_t u;
  __builtin_memcpy(&u, &x, sizeof u);
  return (u & 0x7fffffffu) < 0x7f800000u;
}

inline float sqrt(float x) noexcept { return x > 0.0f ? __builtin_sqrtf(x) : 0.0f; }
inline float fabs(float x) noexcept { return x < 0.0f ? -x : x; }
inline float fmax(float a, float b) noexcept { return a > b ? a : b; }
inline float fmin(float a, float b) noexcept { return a < b ? a : b; }
inline float sq(float x) noexcept { return x * x; }

// Clamp; a NaN input returns the midpoint (never let a NaN reach an actuator).
inline float constrain(float v, float lo, float hi) noexcept {
  if (is_nan(v)) return 0.5f * (lo + hi);
  return v < lo ? lo : (v > hi ? hi : v);
}

namespace detail {
// Cody-Waite split of pi/2: hi has few significant bits so k*hi is exact for |k| < 2^12.
inline constexpr float kPio2Hi = 1.5703125f;
inline constexpr float kPio2Lo = 4.83826794897e-04f;
inline constexpr float kPio2Lo2 = 1.36113932e-11f;

inline int nearest_int(float x) noexcept {
  return static_cast<int>(x >= 0.0f ? x + 0.5f : x - 0.5f);
}
inline float sin_poly(float r) noexcept {  // |r| <= pi/4
  const float r2 = r * r;
  return r + r * r2 * (-1.6666667e-1f + r2 * (8.3333333e-3f + r2 * (-1.9841270e-4f + r2 * 2.7557319e-6f)));
}
inline float cos_poly(float r) noexcept {  // |r| <= pi/4
  const float r2 = r * r;
  return 1.0f + r2 * (-0.5f + r2 * (4.1666668e-2f + r2 * (-1.3888889e-3f + r2 * 2.4801587e-5f)));
}
inline float atan_poly(float t) noexcept {  // |t| <= tan(pi/8)
  const float t2 = t * t;
  return t + t * t2 * (-1.0f / 3.0f + t2 * (0.2f + t2 * (-1.0f / 7.0f + t2 * (1.0f / 9.0f +
                 t2 * (-1.0f / 11.0f + t2 * (1.0f / 13.0f))))));
}
}  // namespace detail

// sin and cos of x (radians) together. Inputs beyond +-1e4 rad are clamped (never happens for
// angles in this code: they are wrapped first).
inline void sincos(float x, float* s, float* c) noexcept {
  x = constrain(x, -1.0e4f, 1.0e4f);
  const int k = detail::nearest_int(x * (2.0f / kPi));
  const float kf = static_cast<float>(k);
  const float r = ((x - kf * detail::kPio2Hi) - kf * detail::kPio2Lo) - kf * detail::kPio2Lo2;
  const float sp = detail::sin_poly(r);
  const float cp = detail::cos_poly(r);
  switch (k & 3) {
    case 0: *s = sp; *c = cp; break;
    case 1: *s = cp; *c = -sp; break;
    case 2: *s = -sp; *c = -cp; break;
    default: *s = -cp; *c = sp; break;
  }
}
inline float sin(float x) noexcept { float s, c; sincos(x, &s, &c); return s; }
inline float cos(float x) noexcept { float s, c; sincos(x, &s, &c); return c; }

inline float atan(float x) noexcept {
  const bool neg = x < 0.0f;
  float a = neg ? -x : x;
  float base = 0.0f;
  if (a > 1.0f) { a = 1.0f / a; }
  const bool inv = (neg ? -x : x) > 1.0f;
  if (a > 0.41421356f) { base = kQuarterPi; a = (a - 1.0f) / (a + 1.0f); }
  float r = base + detail::atan_poly(a);
  if (inv) r = kHalfPi - r;
  return neg ? -r : r;
}

// atan2(y, x) in (-pi, pi]; atan2(0, 0) = 0.
inline float atan2(float y, float x) noexcept {
  if (x > 0.0f) return atan(y / x);
  if (x < 0.0f) return y >= 0.0f ? atan(y / x) + kPi : atan(y / x) - kPi;
  if (y > 0.0f) return kHalfPi;
  if (y < 0.0f) return -kHalfPi;
  return 0.0f;
}
inline float asin(float x) noexcept {
  x = constrain(x, -1.0f, 1.0f);
  return atan2(x, sqrt(1.0f - x * x));
}
inline float acos(float x) noexcept {
  x = constrain(x, -1.0f, 1.0f);
  return atan2(sqrt(1.0f - x * x), x);
}

// Angle wrapped to (-pi, pi]. Bounded: at most a few subtractions for |x| <= 1e4.
inline float wrap_pi(float x) noexcept {
  if (is_nan(x)) return 0.0f;
  x = constrain(x, -1.0e4f, 1.0e4f);
  if (x > kPi || x <= -kPi) {
    const int n = detail::nearest_int(x / kTwoPi);
    x -= static_cast<float>(n) * kTwoPi;
    if (x > kPi) x -= kTwoPi;
    if (x <= -kPi) x += kTwoPi;
  }
  return x;
}

}  // namespace rvp::core::cm
