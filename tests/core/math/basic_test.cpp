// core/math/basic.hpp: classification, exact helpers, sqrt, fmod, wrap_pi.
#include "core/math/basic.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tests/core/math/ulp_check.hpp"

namespace rvp::math::test {
namespace {

const float kInf = std::numeric_limits<float>::infinity();
const float kNan = std::numeric_limits<float>::quiet_NaN();

TEST(MathBasic, Classification) {
  EXPECT_TRUE(is_nan(kNan));
  EXPECT_TRUE(is_nan(-kNan));
  EXPECT_TRUE(is_nan(std::numeric_limits<float>::signaling_NaN()));
  EXPECT_FALSE(is_nan(kInf));
  EXPECT_TRUE(is_inf(-kInf));
  EXPECT_FALSE(is_inf(std::numeric_limits<float>::max()));
  EXPECT_TRUE(is_finite(std::numeric_limits<float>::max()));
  EXPECT_TRUE(is_finite(from_bits(1u)));
  EXPECT_FALSE(is_finite(kInf));
  EXPECT_FALSE(is_finite(kNan));
  EXPECT_TRUE(is_zero(-0.0f));
  EXPECT_FALSE(is_zero(from_bits(1u)));
  EXPECT_TRUE(sign_bit(-0.0f));
  EXPECT_FALSE(sign_bit(0.0f));
  EXPECT_TRUE(is_canonical_nan(quiet_nan()));
}

TEST(MathBasic, FabsCopysign) {
  EXPECT_EQ(bits(rvp::math::fabs(-0.0f)), 0u);
  EXPECT_EQ(rvp::math::fabs(-3.5f), 3.5f);
  EXPECT_EQ(rvp::math::fabs(-kInf), kInf);
  EXPECT_TRUE(is_canonical_nan(rvp::math::fabs(-kNan)));
  EXPECT_EQ(rvp::math::copysign(2.0f, -0.0f), -2.0f);
  EXPECT_EQ(rvp::math::copysign(-2.0f, 1.0f), 2.0f);
}

TEST(MathBasic, SqrtIsCorrectlyRounded) {
  // sqrt of a float is correctly rounded iff it equals the double sqrt rounded to float
  // (double has > 2*24+2 bits, so no double-rounding issue).
  std::uint32_t bad = 0;
  sweep_range(0.0f, std::numeric_limits<float>::max(), 71u, [&](float x) {
    if (bits(rvp::math::sqrt(x)) != bits(static_cast<float>(std::sqrt(static_cast<double>(x))))) ++bad;
  });
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(bits(rvp::math::sqrt(-0.0f)), 0x80000000u);
  EXPECT_EQ(rvp::math::sqrt(kInf), kInf);
  EXPECT_TRUE(is_canonical_nan(rvp::math::sqrt(-1.0f)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::sqrt(-kInf)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::sqrt(-kNan)));
}

TEST(MathBasic, Constrain) {
  EXPECT_EQ(constrain(5.0f, -1.0f, 1.0f), 1.0f);
  EXPECT_EQ(constrain(-5.0f, -1.0f, 1.0f), -1.0f);
  EXPECT_EQ(constrain(0.25f, -1.0f, 1.0f), 0.25f);
  EXPECT_EQ(constrain(kInf, -1.0f, 1.0f), 1.0f);
  EXPECT_EQ(constrain(-kInf, -1.0f, 1.0f), -1.0f);
  EXPECT_EQ(constrain(kNan, 2.0f, 4.0f), 3.0f);  // ArduPilot: NaN -> midpoint
  EXPECT_EQ(constrain(7, 0, 5), 5);
  EXPECT_EQ(constrain(-7, 0, 5), 0);
  static_assert(constrain(3u, 1u, 2u) == 2u, "integer constrain is constexpr");
}

TEST(MathBasic, FmodIsExact) {
  std::mt19937 rng(81u);
  std::uniform_int_distribution<std::uint32_t> pat(0u, 0x7f7fffffu);
  std::uint32_t bad = 0;
  for (int i = 0; i < 200000; ++i) {
    const float x = from_bits(pat(rng) | ((rng() & 1u) << 31));
    const float y = from_bits(pat(rng) | ((rng() & 1u) << 31));
    if (is_zero(y)) continue;
    if (bits(rvp::math::fmod(x, y)) != bits(std::fmod(x, y))) ++bad;
  }
  for (int i = 0; i < 200000; ++i) {  // the trig/wrap use: divisor 2*pi
    const float x = from_bits(pat(rng) | ((rng() & 1u) << 31));
    if (bits(rvp::math::fmod(x, kTwoPi)) != bits(std::fmod(x, kTwoPi))) ++bad;
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_EQ(rvp::math::fmod(5.5f, kInf), 5.5f);
  EXPECT_EQ(bits(rvp::math::fmod(-0.0f, 3.0f)), 0x80000000u);
  EXPECT_EQ(bits(rvp::math::fmod(-6.0f, 3.0f)), 0x80000000u);
  EXPECT_TRUE(is_canonical_nan(rvp::math::fmod(kInf, 3.0f)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::fmod(3.0f, 0.0f)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::fmod(kNan, 3.0f)));
  EXPECT_EQ(rvp::math::fmod(from_bits(7u), from_bits(3u)), from_bits(1u));
}

TEST(MathBasic, WrapPi) {
  const double two_pi = 6.283185307179586;
  ErrorStats st;
  std::uint32_t out_of_range = 0;
  sweep_range(-kWrapPiAccurateMax, kWrapPiAccurateMax, 91u, [&](float x) {
    const float w = wrap_pi(x);
    if (!(w > -kPi && w <= kPi)) ++out_of_range;
    double ref = std::remainder(static_cast<double>(x), two_pi);  // [-pi, pi]
    // Compare on the circle: the float interval edge (kPi > pi) may pick the other representative.
    if (static_cast<double>(w) - ref > 3.0) ref += two_pi;
    if (static_cast<double>(w) - ref < -3.0) ref -= two_pi;
    st.add(ulp_error(w, ref), x);
  });
  report("wrap_pi", st);
  EXPECT_EQ(out_of_range, 0u);
  EXPECT_LE(st.max_ulp, 1.0) << "worst x = " << st.worst_x;
  // Values already inside are returned unchanged, including both interval ends' neighbours.
  for (float x : {0.0f, -0.0f, 1.0f, -3.0f, kPi, from_bits(bits(-kPi) - 1u)}) {
    EXPECT_EQ(bits(wrap_pi(x)), bits(x));
  }
  // -kPi (< -pi) is outside (-kPi, kPi]: -kPi + 2*pi rounds to the float just below kPi.
  EXPECT_EQ(bits(wrap_pi(-kPi)), bits(kPi) - 1u);
  EXPECT_TRUE(is_canonical_nan(wrap_pi(kInf)));
  EXPECT_TRUE(is_canonical_nan(wrap_pi(kNan)));
  // Large arguments: finite and in range.
  for (float x : {1.0e5f, -3.0e7f, 1.0e38f, -std::numeric_limits<float>::max()}) {
    const float w = wrap_pi(x);
    EXPECT_TRUE(w > -kPi && w <= kPi) << x;
  }
}

TEST(MathBasic, Wrap2Pi) {
  std::uint32_t out_of_range = 0;
  sweep_range(-kWrapPiAccurateMax, kWrapPiAccurateMax, 93u, [&](float x) {
    const float w = wrap_2pi(x);
    if (!(w >= 0.0f && w < kTwoPi)) ++out_of_range;
  });
  EXPECT_EQ(out_of_range, 0u);
  EXPECT_EQ(wrap_2pi(-from_bits(1u)), 0.0f);
  EXPECT_NEAR(wrap_2pi(-1.0f), 6.283185307179586 - 1.0, 5e-7);
}

}  // namespace
}  // namespace rvp::math::test
