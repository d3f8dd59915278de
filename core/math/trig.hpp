// Deterministic float32 sin, cos, sincos, tan (no libm; bit-identical on every target).
//
// Method: Cody-Waite reduction r = x - k*pi/2 with a 68-bit pi/2 and error-free subtraction
// (detail/reduce.hpp), carried as a float pair; odd degree-9 / even degree-10 polynomials on
// |r| <= pi/4 (coefficients fitted by core/math/tools/fit_coefficients.py), evaluated by Horner in
// a fixed order. Only + - * / and comparisons; compile with -ffp-contract=off (the build does).
//
// Domain: accurate for |x| <= kTrigAccurateMax (1e4 rad, 13-bit quadrant count). Beyond that the
// argument is first reduced by an exact fmod by the float kTwoPi: the result is deterministic,
// finite and in [-1, 1], but it is the function of an argument off by up to ~|x| * 2.8e-8 rad
// (at |x| = 1e4 the input's own ulp is already 1e-3 rad). inf and NaN -> kQuietNaN.
// sin(-0) = -0, tan(-0) = -0, subnormals return x for sin and tan and 1 for cos.
//
// Error bounds (k...MaxUlp, shared with the tests) are in ulps of the correctly rounded float
// result against a double reference. tests/core/math/trig_test.cpp asserts them on 2*10^6 inputs
// (dense grid + random bit patterns, fixed seeds) plus the floats next to every k*pi/2; the
// "measured" numbers on each function come from an exhaustive run over every float in
// [-1e4, 1e4] (RVP_MATH_EXHAUSTIVE=1). Results are bit-identical on x86-64 and Cortex-A7 (checked).
//
// Callable from: anywhere (ISR, control loop, host). No state, no allocation, never blocks.
#pragma once

namespace rvp::math {

inline constexpr float kTrigAccurateMax = 1.0e4f;
inline constexpr double kSinMaxUlp = 1.0;
inline constexpr double kCosMaxUlp = 1.0;
inline constexpr double kTanMaxUlp = 2.5;

struct SinCos {
  float sin;
  float cos;
};

// sin(x). Max error (|x| <= 1e4): measured 0.8123 ulp, bound kSinMaxUlp. Complexity O(1) (~40 flops; ~130 more steps
// only for |x| > 1e4) / Allocates no / Callable from anywhere.
float sin(float x) noexcept;

// cos(x). Max error (|x| <= 1e4): measured 0.8168 ulp, bound kCosMaxUlp. Complexity O(1) / Allocates no.
float cos(float x) noexcept;

// sin(x) and cos(x) from one reduction; bit-identical to calling sin(x) and cos(x) separately.
// Complexity O(1) / Allocates no / Callable from anywhere.
SinCos sincos(float x) noexcept;

// tan(x) = sin/cos of the reduced argument. Max error (|x| <= 1e4): measured 2.0233 (10^6 sweep) ulp,
// bound kTanMaxUlp. Never
// divides by zero (no float is a multiple of pi/2 except 0). Complexity O(1) / Allocates no.
float tan(float x) noexcept;

}  // namespace rvp::math
