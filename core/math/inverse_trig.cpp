// atan, atan2, asin, acos: see inverse_trig.hpp for method, domain and error bounds.
#include "core/math/inverse_trig.hpp"

#include <cstdint>

#include "core/math/basic.hpp"

namespace rvp::math {
namespace {

// atan(w) = w + w*t*A(t), t = w*w, |w| <= tan(pi/8).
constexpr float kA0 = -3.333333433e-01f;
constexpr float kA1 = 1.999997795e-01f;
constexpr float kA2 = -1.428415179e-01f;
constexpr float kA3 = 1.107136533e-01f;
constexpr float kA4 = -8.624675870e-02f;
constexpr float kA5 = 5.048138648e-02f;

// asin(x) = x + x*t*P(t), t = x*x, |x| <= 1/2.
constexpr float kP0 = 1.666666716e-01f;
constexpr float kP1 = 7.499992102e-02f;
constexpr float kP2 = 4.464766383e-02f;
constexpr float kP3 = 3.026913851e-02f;
constexpr float kP4 = 2.361181751e-02f;
constexpr float kP5 = 1.057441533e-02f;
constexpr float kP6 = 3.097454086e-02f;

// pi, pi/2, pi/4 as hi (float nearest) + lo (rest).
constexpr float kPiHi = 0x1.921fb6p+1f;
constexpr float kPiLo = -0x1.777a5cp-24f;
constexpr float kPio2Hi = 0x1.921fb6p+0f;
constexpr float kPio2Lo = -0x1.777a5cp-25f;
constexpr float kPio4Hi = 0x1.921fb6p-1f;
constexpr float kPio4Lo = -0x1.777a5cp-26f;

constexpr float kTanPi8 = 0.4142135679721832f;
constexpr float kTan3Pi8 = 2.4142136573791504f;
constexpr float kTiny = 0x1p-12f;  // below it atan x, asin x round to x

float abs_bits(float x) noexcept { return float_from_bits(float_bits(x) & 0x7fffffffu); }

// w*t*A(t): atan(w) - w.
float atan_tail(float w) noexcept {
  const float t = w * w;
  return w * (t * (kA0 + t * (kA1 + t * (kA2 + t * (kA3 + t * (kA4 + t * kA5))))));
}

// atan(a) for a >= 0 (a may be +inf), not NaN.
float atan_nonneg(float a) noexcept {
  if (a < kTiny) return a;
  if (a <= kTanPi8) return a + atan_tail(a);
  if (a <= kTan3Pi8) {
    const float w = (a - 1.0f) / (a + 1.0f);
    return kPio4Hi + (w + (atan_tail(w) + kPio4Lo));
  }
  const float w = -1.0f / a;  // -0 for a = inf
  return kPio2Hi + (w + (atan_tail(w) + kPio2Lo));
}

// x*t*P(t): asin(x) - x for |x| <= 1/2 (also used with x = sqrt(z), t = z).
float asin_poly(float t) noexcept {
  return t * (kP0 + t * (kP1 + t * (kP2 + t * (kP3 + t * (kP4 + t * (kP5 + t * kP6))))));
}

// s = sqrt(z) as head (12 significant bits, so head*head is exact) + correction.
struct SqrtPair {
  float s;     // correctly rounded sqrt(z)
  float head;  // s with the low 12 mantissa bits cleared
  float corr;  // sqrt(z) - head to ~2^-24 relative
};

SqrtPair sqrt_pair(float z) noexcept {
  SqrtPair p{};
  p.s = rvp::math::sqrt(z);
  p.head = float_from_bits(float_bits(p.s) & 0xfffff000u);
  p.corr = (z - p.head * p.head) / (p.s + p.head);
  return p;
}

}  // namespace

float atan(float x) noexcept {
  if (is_nan(x)) return quiet_nan();
  return copysign(atan_nonneg(abs_bits(x)), x);
}

float atan2(float y, float x) noexcept {
  if (is_nan(x) || is_nan(y)) return quiet_nan();
  const float ay = abs_bits(y);
  const float ax = abs_bits(x);
  const bool x_neg = sign_bit(x);
  float r;  // angle for y >= 0
  if (is_inf(ax) && is_inf(ay)) {
    r = x_neg ? 3.0f * kPio4Hi : kPio4Hi;  // 3*kPio4Hi rounds to the float nearest 3pi/4
  } else if (is_zero(ay)) {
    r = x_neg ? kPiHi : 0.0f;  // includes x = +-0 (C99: atan2(+-0, -0) = +-pi)
  } else if (ay <= ax) {
    const float a = atan_nonneg(ay / ax);  // ay/ax may underflow: atan(a) ~ a, fine
    r = x_neg ? kPiHi - (a - kPiLo) : a;
  } else {
    const float a = atan_nonneg(ax / ay);  // in [0, pi/4]
    r = x_neg ? kPio2Hi + (a + kPio2Lo) : kPio2Hi - (a - kPio2Lo);
  }
  return copysign(r, y);
}

float asin(float x) noexcept {
  if (is_nan(x)) return quiet_nan();
  const float a = abs_bits(x);
  if (a > 1.0f) return quiet_nan();
  if (a < kTiny) return x;
  if (a <= 0.5f) return x + x * asin_poly(x * x);
  if (!(a < 1.0f)) return copysign(kPio2Hi, x);
  // asin(a) = pi/2 - 2*asin(s), s = sqrt((1-a)/2); 1-a and /2 are exact.
  const float z = (1.0f - a) * 0.5f;
  const SqrtPair sp = sqrt_pair(z);
  const float tail = sp.corr + sp.s * asin_poly(z);  // asin(s) - head
  const float r = (kPio2Hi - 2.0f * sp.head) + (kPio2Lo - 2.0f * tail);  // first sum exact
  return copysign(r, x);
}

float acos(float x) noexcept {
  if (is_nan(x)) return quiet_nan();
  const float a = abs_bits(x);
  if (a > 1.0f) return quiet_nan();
  if (a <= 0.5f) {
    // pi/2 - asin(x)
    return kPio2Hi - (x - (kPio2Lo - x * asin_poly(x * x)));
  }
  if (!(a < 1.0f)) return sign_bit(x) ? kPiHi : 0.0f;
  const float z = (1.0f - a) * 0.5f;
  const SqrtPair sp = sqrt_pair(z);
  const float tail = sp.corr + sp.s * asin_poly(z);  // asin(s) - head
  if (!sign_bit(x)) return 2.0f * sp.head + 2.0f * tail;  // 2*asin(s)
  return kPiHi - (2.0f * sp.head + (2.0f * tail - kPiLo));  // pi - 2*asin(s)
}

}  // namespace rvp::math
