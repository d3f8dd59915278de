// Deterministic float32 exp and log (no libm; bit-identical on every target).
//
// exp: k = nearest(x / ln2), r = x - k*ln2 with a 2-part Cody-Waite ln2 (k*ln2_hi exact) and the
// subtraction error kept; exp(r) = 1 + r + r^2*E(r) (degree 7), scaled by 2^k with at most two
// exact power-of-two multiplies (one final rounding also for subnormal results).
// log: x = 2^e * m, m in [sqrt(2)/2, sqrt(2)), f = m - 1 (exact), s = f/(2+f),
// log(1+f) = f - (f^2/2 - s*(f^2/2 + R(s^2))) with R of degree 4 in s^2, plus e*ln2 as a pair.
// Coefficients from core/math/tools/fit_coefficients.py; Horner, fixed evaluation order.
//
// Error bounds (k...MaxUlp, shared with the tests) are in ulps of the correctly rounded float
// result against a double reference; tests/core/math/exp_log_test.cpp asserts them on 2*10^6
// inputs each; "measured" is exhaustive (RVP_MATH_EXHAUSTIVE=1) unless marked "(10^6 sweep)".
//
// Callable from: anywhere (ISR, control loop, host). No state, no allocation, never blocks.
#pragma once

namespace rvp::math {

inline constexpr double kExpMaxUlp = 1.0;
inline constexpr double kLogMaxUlp = 1.0;

// exp(x), all x. exp(x) = +inf for x > ~88.7228 (overflow), +0 for x < ~-103.97 (underflow),
// subnormal results in between. exp(+-0) = 1 exactly, exp(-inf) = +0, exp(+inf) = +inf,
// NaN -> kQuietNaN. Max error (every float in [-104, 89], subnormal results included): measured
// 0.8028 (10^6 sweep) ulp, bound kExpMaxUlp. Complexity O(1) (~20 flops, no divide) /
// Allocates no / Callable from anywhere.
float exp(float x) noexcept;

// Natural logarithm, x > 0 including subnormals. log(+-0) = -inf, log(1) = +0, log(+inf) = +inf,
// x < 0 (including -inf) and NaN -> kQuietNaN. Max error (every positive float): measured
// 0.8240 (10^6 sweep) ulp, bound kLogMaxUlp.
// Complexity O(1) (~20 flops, 1 divide) / Allocates no / Callable from anywhere.
float log(float x) noexcept;

}  // namespace rvp::math
