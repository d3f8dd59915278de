// Deterministic float32 atan, atan2, asin, acos (no libm; bit-identical on every target).
//
// Method: atan reduces |x| to |w| <= tan(pi/8) with w = x, (x-1)/(x+1) or -1/x and adds pi/4 or
// pi/2 as a float pair; asin/acos use x directly for |x| <= 1/2 and
// asin(x) = pi/2 - 2*asin(sqrt((1-x)/2)) above, with the square root carried to ~36 bits
// (12-bit head + correction). Polynomials in t = w^2 (degree 13 odd for atan, 15 for asin),
// coefficients from core/math/tools/fit_coefficients.py, Horner, fixed order.
//
// Special values follow C99 Annex F: atan(+-inf) = +-pi/2; atan2 of signed zeros/infinities as
// in F.9.1.4 (atan2(+-0, -0) = +-pi, atan2(+-inf, -inf) = +-3pi/4, ...); asin/acos outside
// [-1, 1] and every NaN -> kQuietNaN. Signed zeros and subnormals pass through atan/asin.
//
// Error bounds (k...MaxUlp, shared with the tests) are in ulps of the correctly rounded float
// result against a double reference; tests/core/math/inverse_trig_test.cpp asserts them on >= 10^6
// inputs each. "measured" numbers are exhaustive over the domain (RVP_MATH_EXHAUSTIVE=1) unless
// marked "(10^6 sweep)".
//
// Callable from: anywhere (ISR, control loop, host). No state, no allocation, never blocks.
#pragma once

namespace rvp::math {

inline constexpr double kAtanMaxUlp = 2.0;
inline constexpr double kAtan2MaxUlp = 2.5;
inline constexpr double kAsinMaxUlp = 1.0;
inline constexpr double kAcosMaxUlp = 1.0;

// atan(x), all x. Max error: measured 1.7758 (10^6 sweep) ulp, bound kAtanMaxUlp. Complexity O(1) (~25 flops, <= 1 divide) /
// Allocates no / Callable from anywhere.
float atan(float x) noexcept;

// Angle of (x, y) in [-pi, pi] (float: [-kPi, kPi]), all finite and infinite inputs.
// Max error: measured 2.1358 (10^6 sweep) ulp, bound kAtan2MaxUlp. Complexity O(1) (2 divides) / Allocates no.
float atan2(float y, float x) noexcept;

// asin(x) for x in [-1, 1]. Max error: measured 0.6330 (10^6 sweep) ulp, bound kAsinMaxUlp. Complexity O(1) (1 sqrt, 1 divide) /
// Allocates no / Callable from anywhere.
float asin(float x) noexcept;

// acos(x) for x in [-1, 1], result in [0, pi]. Max error: measured 0.7587 (10^6 sweep) ulp, bound kAcosMaxUlp. Complexity O(1) /
// Allocates no / Callable from anywhere.
float acos(float x) noexcept;

}  // namespace rvp::math
