// tanh: see hyperbolic.hpp.
#include "core/math/hyperbolic.hpp"

#include "core/math/basic.hpp"
#include "core/math/exp_log.hpp"

namespace rvp::math {
namespace {

// tanh(x) = x + x*t*T(t), t = x*x, |x| <= 0.55.
constexpr float kT0 = -3.333333433e-01f;
constexpr float kT1 = 1.333333403e-01f;
constexpr float kT2 = -5.396824330e-02f;
constexpr float kT3 = 2.186923660e-02f;
constexpr float kT4 = -8.859904483e-03f;
constexpr float kT5 = 3.568007611e-03f;
constexpr float kT6 = -1.357098809e-03f;
constexpr float kT7 = 3.690374433e-04f;

constexpr float kTiny = 0x1p-12f;  // tanh x rounds to x below it
constexpr float kPolyMax = 0.55f;
constexpr float kSaturate = 9.1f;

}  // namespace

float tanh(float x) noexcept {
  if (is_nan(x)) return quiet_nan();
  const float a = float_from_bits(float_bits(x) & 0x7fffffffu);
  if (a < kTiny) return x;
  if (a <= kPolyMax) {
    const float t = x * x;
    return x + x * (t * (kT0 + t * (kT1 + t * (kT2 + t * (kT3 + t * (kT4 + t * (kT5 + t * (kT6 + t * kT7))))))));
  }
  if (a >= kSaturate) return copysign(1.0f, x);
  const float e = rvp::math::exp(2.0f * a);
  return copysign(1.0f - 2.0f / (e + 1.0f), x);
}

}  // namespace rvp::math
