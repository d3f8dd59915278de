// Exact fmod and the wrap_pi / wrap_2pi angle reductions (see basic.hpp).
#include "core/math/basic.hpp"

#include "core/math/detail/reduce.hpp"

namespace rvp::math {

float fmod(float x, float y) noexcept {
  if (is_nan(x) || is_nan(y) || is_inf(x) || is_zero(y)) return quiet_nan();
  if (is_inf(y) || is_zero(x)) return x;
  const float ax = float_from_bits(float_bits(x) & 0x7fffffffu);
  const float ay = float_from_bits(float_bits(y) & 0x7fffffffu);
  if (ax < ay) return x;
  // Long division in binary: d runs through ay*2^j from the largest j with d <= ax down to j = 0.
  // Invariant r < 2d, so each r - d is exact (Sterbenz); doubling/halving ay*2^j is exact, also
  // for subnormal ay, because the halving revisits the values the doubling produced.
  float d = ay;
  while (d * 2.0f <= ax) d = d * 2.0f;  // exact doubling; an overflow to inf ends the loop
  float r = ax;
  for (;;) {
    if (r >= d) r = r - d;
    if (!(d > ay)) break;
    d = d * 0.5f;
  }
  return copysign(r, x);
}

namespace {

// x - 2*pi*n for the n that lands in (-pi, pi], for |x| <= kWrapPiAccurateMax.
float wrap_pi_reduced(float x) noexcept {
  constexpr float kInvTwoPi = 0x1.45f306p-3f;
  const float q = x * kInvTwoPi;
  std::int32_t n = static_cast<std::int32_t>(q + (q < 0.0f ? -0.5f : 0.5f));
  detail::FloatPair r = detail::reduce_pio2(x, 4 * n);
  if (r.hi > kPi) {
    r = detail::reduce_pio2(x, 4 * (n + 1));
  } else if (!(r.hi > -kPi)) {
    r = detail::reduce_pio2(x, 4 * (n - 1));
  }
  return r.hi;
}

}  // namespace

float wrap_pi(float x) noexcept {
  if (!is_finite(x)) return quiet_nan();
  if (x > -kPi && x <= kPi) return x;
  if (x >= -kWrapPiAccurateMax && x <= kWrapPiAccurateMax) return wrap_pi_reduced(x);
  float r = fmod(x, kTwoPi);  // exact, in (-kTwoPi, kTwoPi)
  if (r > kPi) r = r - kTwoPi;  // exact (Sterbenz)
  if (!(r > -kPi)) r = r + kTwoPi;
  return r;
}

float wrap_2pi(float x) noexcept {
  constexpr float kTwoPiLo = -0x1.777a5cp-23f;  // 2*pi - kTwoPi
  const float r = wrap_pi(x);
  if (is_nan(r) || !(r < 0.0f)) return r;
  const float w = (kTwoPi + r) + kTwoPiLo;
  return w < kTwoPi ? w : 0.0f;  // a tiny negative angle rounds up to 2*pi: that is angle 0
}

}  // namespace rvp::math
