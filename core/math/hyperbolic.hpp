// Deterministic float32 tanh, for smooth saturations in controllers (no libm).
//
// |x| <= 0.55: odd polynomial x + x*t*T(t), t = x^2 (degree 17, coefficients from
// core/math/tools/fit_coefficients.py). 0.55 < |x| < 9.1: 1 - 2/(exp(2|x|) + 1) with our exp.
// |x| >= 9.1: +-1 (tanh(9.1) rounds to 1 in float). tanh(+-inf) = +-1, signed zeros and
// subnormals pass through, NaN -> kQuietNaN.
//
// Error bound (kTanhMaxUlp, shared with tests/core/math/hyperbolic_test.cpp) in ulps of the
// correctly rounded float result against a double reference; "measured" is exhaustive over all
// floats (RVP_MATH_EXHAUSTIVE=1) unless marked "(10^6 sweep)".
//
// Callable from: anywhere (ISR, control loop, host). No state, no allocation, never blocks.
#pragma once

namespace rvp::math {

inline constexpr double kTanhMaxUlp = 2.0;

// tanh(x), all x. Max error: measured 1.3874 (10^6 sweep) ulp, bound kTanhMaxUlp. Complexity O(1) (one exp + one divide at most) /
// Allocates no / Callable from anywhere.
float tanh(float x) noexcept;

}  // namespace rvp::math
