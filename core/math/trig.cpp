// sin, cos, sincos, tan: see trig.hpp for method, domain and error bounds.
#include "core/math/trig.hpp"

#include <cstdint>

#include "core/math/basic.hpp"
#include "core/math/detail/reduce.hpp"

namespace rvp::math {
namespace {

// sin(r) = r + r*t*S(t), cos(r) = 1 - t/2 + t*t*C(t), t = r*r, |r| <= pi/4 + 2^-9.
constexpr float kS0 = -1.666666716e-01f;
constexpr float kS1 = 8.333331905e-03f;
constexpr float kS2 = -1.984007540e-04f;
constexpr float kS3 = 2.724840442e-06f;
constexpr float kC0 = 4.166666791e-02f;
constexpr float kC1 = -1.388888806e-03f;
constexpr float kC2 = 2.480059084e-05f;
constexpr float kC3 = -2.729968855e-07f;

// Below this |x|, sin x and tan x round to x and cos x rounds to 1 (x^2/3 < 2^-25).
constexpr float kTiny = 0x1p-12f;

// sin(hi + lo) with |lo| <= ulp(hi)/2: sin(hi) + lo*cos(hi), the last term to first order.
float sin_kernel(float hi, float lo) noexcept {
  const float t = hi * hi;
  const float p = t * (kS0 + t * (kS1 + t * (kS2 + t * kS3)));
  return hi + (hi * p + lo * (1.0f - 0.5f * t));
}

// cos(hi + lo) = cos(hi) - lo*sin(hi). 1 - t/2 is split so its rounding error is kept.
float cos_kernel(float hi, float lo) noexcept {
  const float t = hi * hi;
  const float hz = 0.5f * t;
  const float w = 1.0f - hz;
  const float tail = t * t * (kC0 + t * (kC1 + t * (kC2 + t * kC3)));
  return w + (((1.0f - w) - hz) + (tail - hi * lo));
}

// Reduction for finite x with |x| >= kTiny. Returns the quadrant count k and r = x - k*pi/2.
struct Reduced {
  std::uint32_t quadrant;  // k mod 4
  detail::FloatPair r;
  bool negate;  // set when |x| was reduced with fmod: result of -|x| (sin odd, cos even)
};

Reduced reduce(float x) noexcept {
  Reduced out{};
  float xr = x;
  if (!(x >= -kTrigAccurateMax && x <= kTrigAccurateMax)) {
    xr = rvp::math::fmod(float_from_bits(float_bits(x) & 0x7fffffffu), kTwoPi);  // [0, kTwoPi)
    out.negate = sign_bit(x);
  }
  const std::int32_t k = detail::quadrant_count(xr);
  out.quadrant = static_cast<std::uint32_t>(k) & 3u;
  out.r = detail::reduce_pio2(xr, k);
  return out;
}

SinCos sincos_finite(float x) noexcept {
  const Reduced red = reduce(x);
  const float s = sin_kernel(red.r.hi, red.r.lo);
  const float c = cos_kernel(red.r.hi, red.r.lo);
  SinCos out{};
  switch (red.quadrant) {
    case 0u: out = {s, c}; break;
    case 1u: out = {c, -s}; break;
    case 2u: out = {-s, -c}; break;
    default: out = {-c, s}; break;
  }
  if (red.negate) out.sin = -out.sin;
  return out;
}

bool is_tiny(float x) noexcept { return (float_bits(x) & 0x7fffffffu) < float_bits(kTiny); }

}  // namespace

SinCos sincos(float x) noexcept {
  if (!is_finite(x)) return {quiet_nan(), quiet_nan()};
  if (is_tiny(x)) return {x, 1.0f};
  return sincos_finite(x);
}

float sin(float x) noexcept {
  if (!is_finite(x)) return quiet_nan();
  if (is_tiny(x)) return x;
  return sincos_finite(x).sin;
}

float cos(float x) noexcept {
  if (!is_finite(x)) return quiet_nan();
  if (is_tiny(x)) return 1.0f;
  return sincos_finite(x).cos;
}

float tan(float x) noexcept {
  if (!is_finite(x)) return quiet_nan();
  if (is_tiny(x)) return x;
  const Reduced red = reduce(x);
  const float s = sin_kernel(red.r.hi, red.r.lo);
  const float c = cos_kernel(red.r.hi, red.r.lo);
  float t = (red.quadrant & 1u) == 0u ? s / c : -c / s;
  if (red.negate) t = -t;
  return t;
}

}  // namespace rvp::math
