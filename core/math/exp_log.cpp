// exp and log: see exp_log.hpp for method, domain and error bounds.
#include "core/math/exp_log.hpp"

#include <cstdint>

#include "core/math/basic.hpp"

namespace rvp::math {
namespace {

// exp(r) = 1 + r + r*r*E(r), |r| <= ln2/2.
constexpr float kE0 = 5.000000000e-01f;
constexpr float kE1 = 1.666666716e-01f;
constexpr float kE2 = 4.166646674e-02f;
constexpr float kE3 = 8.333310485e-03f;
constexpr float kE4 = 1.393364160e-03f;
constexpr float kE5 = 1.989098091e-04f;

// log(1+f) = 2s + s*z*L(z), s = f/(2+f), z = s*s, |s| <= 3 - 2*sqrt(2).
constexpr float kL0 = 6.666666865e-01f;
constexpr float kL1 = 4.000012279e-01f;
constexpr float kL2 = 2.855082154e-01f;
constexpr float kL3 = 2.333046794e-01f;

// ln2 = kLn2Hi + kLn2Lo (+5.5e-14); kLn2Hi has 15 significant bits: k*kLn2Hi exact for |k| < 2^9.
constexpr float kLn2Hi = 0x1.62e4p-1f;
constexpr float kLn2Lo = 0x1.7f7d1cp-20f;
constexpr float kLog2e = 0x1.715476p+0f;

constexpr float kExpOverflow = 89.0f;      // exp(89) > FLT_MAX: +inf
constexpr float kExpUnderflow = -104.0f;   // exp(-104) < 2^-150: +0

// 2^n for n in [-126, 127], exact.
float pow2(std::int32_t n) noexcept {
  return float_from_bits(static_cast<std::uint32_t>(n + 127) << 23);
}

}  // namespace

float exp(float x) noexcept {
  if (is_nan(x)) return quiet_nan();
  if (x > kExpOverflow) return infinity();
  if (x < kExpUnderflow) return 0.0f;
  const float q = x * kLog2e;
  const std::int32_t k = static_cast<std::int32_t>(q + (q < 0.0f ? -0.5f : 0.5f));  // [-150, 128]
  const float fk = static_cast<float>(k);
  const float hi = x - fk * kLn2Hi;  // exact
  const float lo = -(fk * kLn2Lo);
  // r = hi + lo rounded, c = its rounding error (two_sum inline to keep this file standalone).
  const float r = hi + lo;
  const float bb = r - hi;
  const float c = (hi - (r - bb)) + (lo - bb);
  // exp(r + c) = exp(r) * (1 + c) ~= 1 + r + r^2*E(r) + c*(1 + r)
  const float p = r * r * (kE0 + r * (kE1 + r * (kE2 + r * (kE3 + r * (kE4 + r * kE5)))));
  const float y = 1.0f + (r + (p + (c + c * r)));
  if (k > 127) return y * pow2(127) * pow2(k - 127);  // may overflow to +inf: correct
  if (k < -126) return y * pow2(k + 64) * pow2(-64);  // subnormal: single rounding at the end
  return y * pow2(k);
}

float log(float x) noexcept {
  if (is_nan(x)) return quiet_nan();
  if (is_zero(x)) return -infinity();
  if (x < 0.0f) return quiet_nan();
  if (is_inf(x)) return x;
  std::uint32_t ix = float_bits(x);
  std::int32_t e = 0;
  if (ix < 0x00800000u) {  // subnormal: scale into the normal range
    ix = float_bits(x * 0x1p25f);
    e = -25;
  }
  e += static_cast<std::int32_t>(ix >> 23) - 127;
  float m = float_from_bits((ix & 0x007fffffu) | 0x3f800000u);  // [1, 2)
  if (m > kSqrt2) {
    m = m * 0.5f;
    e += 1;
  }
  const float f = m - 1.0f;  // exact (Sterbenz), in [-0.293, 0.414]
  const float s = f / (2.0f + f);
  const float z = s * s;
  const float rz = z * (kL0 + z * (kL1 + z * (kL2 + z * kL3)));
  const float hfsq = 0.5f * f * f;
  const float fe = static_cast<float>(e);
  // log(x) = e*ln2_hi + (f - (hfsq - (s*(hfsq + R) + e*ln2_lo))); e*ln2_hi exact.
  return fe * kLn2Hi + (f - (hfsq - (s * (hfsq + rz) + fe * kLn2Lo)));
}

}  // namespace rvp::math
