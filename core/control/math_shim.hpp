// math_shim: the names core/control uses for its float32 math (namespace rvp::core::cm), all
// forwarding to core/math (rvp::math), the project's deterministic implementations (bit-identical
// on x86-64, Cortex-A7 and Cortex-M4F; DESIGN.md §5). No maths is implemented here any more.
//
// Why keep the names: two deliberate control-side semantics differ from rvp::math, and a
// controller must never see a NaN from them:
//  - cm::sqrt(x) returns 0 for x <= 0 or NaN (rvp::math::sqrt returns NaN for x < 0), because the
//    callers take square roots of differences that can round slightly below zero;
//  - cm::asin/cm::acos clamp the argument to [-1, 1] (rounding pushes dot products past 1);
//  - cm::wrap_pi(NaN) returns 0 (a NaN heading must not spread through the loops);
//  - cm::sincos(x, &s, &c) writes through pointers (the callers' existing shape).
// Everything else is a using-declaration of the rvp::math function of the same name.
// Complexity O(1) / Allocates no / Callable from anywhere (ISR, control loop, host).
#pragma once

#include "core/math/basic.hpp"
#include "core/math/inverse_trig.hpp"
#include "core/math/trig.hpp"

namespace rvp::core::cm {

using rvp::math::kDegToRad;
using rvp::math::kHalfPi;
using rvp::math::kPi;
using rvp::math::kQuarterPi;
using rvp::math::kRadToDeg;
using rvp::math::kTwoPi;
inline constexpr float kGravity_mps2 = 9.80665f;

using rvp::math::atan;
using rvp::math::atan2;
using rvp::math::constrain;  // NaN -> midpoint
using rvp::math::cos;
using rvp::math::fabs;
using rvp::math::is_finite;
using rvp::math::is_nan;
using rvp::math::sin;
using rvp::math::sq;

inline float sqrt(float x) noexcept { return x > 0.0f ? rvp::math::sqrt(x) : 0.0f; }
inline float asin(float x) noexcept { return rvp::math::asin(rvp::math::constrain(x, -1.0f, 1.0f)); }
inline float acos(float x) noexcept { return rvp::math::acos(rvp::math::constrain(x, -1.0f, 1.0f)); }
inline float wrap_pi(float x) noexcept { return rvp::math::is_nan(x) ? 0.0f : rvp::math::wrap_pi(x); }
inline float fmax(float a, float b) noexcept { return a > b ? a : b; }
inline float fmin(float a, float b) noexcept { return a < b ? a : b; }

inline void sincos(float x, float* s, float* c) noexcept {
  const rvp::math::SinCos sc = rvp::math::sincos(x);
  *s = sc.sin;
  *c = sc.cos;
}

}  // namespace rvp::core::cm
