// core/math/trig.hpp: error sweeps against double std::sin/cos/tan, and special values.
#include "core/math/trig.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/math/basic.hpp"
#include "tests/core/math/ulp_check.hpp"

namespace rvp::math::test {
namespace {

constexpr float kMax = kTrigAccurateMax;

TEST(MathTrig, SinWithinBound) {
  ErrorStats st;
  auto check = [&](float x) { st.add(ulp_error(rvp::math::sin(x), std::sin(static_cast<double>(x))), x); };
  sweep_range(-kMax, kMax, 101u, check);
  sweep_range(-8.0f, 8.0f, 102u, check);
  report("sin", st);
  EXPECT_GE(st.count, 1000000u * kSweepHalf / 500000u);
  EXPECT_LE(st.max_ulp, kSinMaxUlp) << "worst x = " << st.worst_x;
}

TEST(MathTrig, CosWithinBound) {
  ErrorStats st;
  auto check = [&](float x) { st.add(ulp_error(rvp::math::cos(x), std::cos(static_cast<double>(x))), x); };
  sweep_range(-kMax, kMax, 201u, check);
  sweep_range(-8.0f, 8.0f, 202u, check);
  report("cos", st);
  EXPECT_LE(st.max_ulp, kCosMaxUlp) << "worst x = " << st.worst_x;
}

TEST(MathTrig, TanWithinBound) {
  ErrorStats st;
  auto check = [&](float x) { st.add(ulp_error(rvp::math::tan(x), std::tan(static_cast<double>(x))), x); };
  sweep_range(-kMax, kMax, 301u, check);
  sweep_range(-8.0f, 8.0f, 302u, check);
  report("tan", st);
  EXPECT_LE(st.max_ulp, kTanMaxUlp) << "worst x = " << st.worst_x;
}

TEST(MathTrig, SincosIsBitIdenticalToSinAndCos) {
  std::uint32_t mismatches = 0;
  sweep_range(-kMax, kMax, 401u, [&](float x) {
    const SinCos sc = rvp::math::sincos(x);
    if (bits(sc.sin) != bits(rvp::math::sin(x)) || bits(sc.cos) != bits(rvp::math::cos(x))) ++mismatches;
  });
  EXPECT_EQ(mismatches, 0u);
}

TEST(MathTrig, NearMultiplesOfHalfPi) {
  // Floats adjacent to k*pi/2 stress the reduction (catastrophic cancellation).
  ErrorStats st;
  for (int k = -6366; k <= 6366; ++k) {
    const float c = static_cast<float>(static_cast<double>(k) * 1.5707963267948966);
    std::uint32_t b = bits(c);
    for (int d = -8; d <= 8; ++d) {
      const float x = from_bits(static_cast<std::uint32_t>(static_cast<std::int64_t>(b) + d));
      if (!(std::fabs(x) <= kMax)) continue;
      st.add(ulp_error(rvp::math::sin(x), std::sin(static_cast<double>(x))), x);
      st.add(ulp_error(rvp::math::cos(x), std::cos(static_cast<double>(x))), x);
    }
  }
  report("sin/cos@k*pi/2", st);
  EXPECT_LE(st.max_ulp, std::max(kSinMaxUlp, kCosMaxUlp)) << "worst x = " << st.worst_x;
}

TEST(MathTrig, SpecialValues) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float x : {inf, -inf, nan, -nan}) {
    EXPECT_TRUE(is_canonical_nan(rvp::math::sin(x)));
    EXPECT_TRUE(is_canonical_nan(rvp::math::cos(x)));
    EXPECT_TRUE(is_canonical_nan(rvp::math::tan(x)));
    EXPECT_TRUE(is_canonical_nan(rvp::math::sincos(x).sin));
    EXPECT_TRUE(is_canonical_nan(rvp::math::sincos(x).cos));
  }
  EXPECT_EQ(bits(rvp::math::sin(0.0f)), 0u);
  EXPECT_EQ(bits(rvp::math::sin(-0.0f)), 0x80000000u);
  EXPECT_EQ(bits(rvp::math::tan(-0.0f)), 0x80000000u);
  EXPECT_EQ(rvp::math::cos(0.0f), 1.0f);
  EXPECT_EQ(rvp::math::cos(-0.0f), 1.0f);
  const float denorm = from_bits(0x00000123u);
  EXPECT_EQ(bits(rvp::math::sin(denorm)), bits(denorm));
  EXPECT_EQ(bits(rvp::math::sin(-denorm)), bits(-denorm));
  EXPECT_EQ(rvp::math::cos(denorm), 1.0f);
  EXPECT_EQ(rvp::math::sin(kHalfPi), 1.0f);
  EXPECT_EQ(rvp::math::cos(kPi), -1.0f);
}

TEST(MathTrig, LargeArgumentsFiniteAndBounded) {
  // Beyond kTrigAccurateMax: no accuracy promise, but finite, in [-1, 1], sin odd, cos even,
  // sin^2 + cos^2 ~ 1, and close to the value of the argument's fmod by kTwoPi.
  std::mt19937 rng(7u);
  std::uniform_int_distribution<std::uint32_t> mag(bits(kMax), 0x7f7fffffu);
  for (int i = 0; i < 20000; ++i) {
    const float x = from_bits(mag(rng));
    const SinCos sc = rvp::math::sincos(x);
    ASSERT_TRUE(std::isfinite(sc.sin) && std::isfinite(sc.cos)) << x;
    ASSERT_LE(std::fabs(sc.sin), 1.0f);
    ASSERT_LE(std::fabs(sc.cos), 1.0f);
    ASSERT_EQ(bits(rvp::math::sin(-x)), bits(-sc.sin));
    ASSERT_EQ(bits(rvp::math::cos(-x)), bits(sc.cos));
    const double n2 = static_cast<double>(sc.sin) * sc.sin + static_cast<double>(sc.cos) * sc.cos;
    ASSERT_NEAR(n2, 1.0, 1e-6);
    const float r = rvp::math::fmod(x, kTwoPi);
    ASSERT_LE(ulp_error(sc.sin, std::sin(static_cast<double>(r))), kSinMaxUlp);
    ASSERT_TRUE(std::isfinite(rvp::math::tan(x)));
  }
}

}  // namespace
}  // namespace rvp::math::test
