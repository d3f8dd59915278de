// core/math/inverse_trig.hpp: error sweeps against double std::atan/atan2/asin/acos, special values.
#include "core/math/inverse_trig.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/math/basic.hpp"
#include "tests/core/math/ulp_check.hpp"

namespace rvp::math::test {
namespace {

constexpr float kFltMax = std::numeric_limits<float>::max();

TEST(MathInverseTrig, AtanWithinBound) {
  ErrorStats st;
  auto check = [&](float x) { st.add(ulp_error(rvp::math::atan(x), std::atan(static_cast<double>(x))), x); };
  sweep_range(-kFltMax, kFltMax, 11u, check);
  sweep_range(-4.0f, 4.0f, 12u, check);
  report("atan", st);
  EXPECT_LE(st.max_ulp, kAtanMaxUlp) << "worst x = " << st.worst_x;
}

TEST(MathInverseTrig, Atan2WithinBound) {
  ErrorStats st;
  auto check = [&](float y, float x) {
    st.add(ulp_error(rvp::math::atan2(y, x), std::atan2(static_cast<double>(y), static_cast<double>(x))), y, x);
  };
  // Random pairs of finite bit patterns (all magnitudes, both signs).
  std::mt19937 rng(13u);
  std::uniform_int_distribution<std::uint32_t> pat(0u, 0x7f7fffffu);
  for (std::uint32_t i = 0; i < kSweepHalf; ++i) {
    const float y = from_bits(pat(rng) | ((rng() & 1u) << 31));
    const float x = from_bits(pat(rng) | ((rng() & 1u) << 31));
    check(y, x);
  }
  // Dense grid on the unit circle and on rays of moderate magnitude (the controller use).
  for (std::uint32_t i = 0; i < kSweepHalf; ++i) {
    const double a = -3.141592653589793 + 6.283185307179586 * (static_cast<double>(i) / kSweepHalf);
    const double r = 0.01 + 100.0 * static_cast<double>(i % 997) / 997.0;
    check(static_cast<float>(r * std::sin(a)), static_cast<float>(r * std::cos(a)));
  }
  report("atan2", st);
  EXPECT_LE(st.max_ulp, kAtan2MaxUlp) << "worst y = " << st.worst_x << " x = " << st.worst_y;
}

TEST(MathInverseTrig, AsinWithinBound) {
  ErrorStats st;
  auto check = [&](float x) { st.add(ulp_error(rvp::math::asin(x), std::asin(static_cast<double>(x))), x); };
  sweep_range(-1.0f, 1.0f, 21u, check);
  report("asin", st);
  EXPECT_LE(st.max_ulp, kAsinMaxUlp) << "worst x = " << st.worst_x;
}

TEST(MathInverseTrig, AcosWithinBound) {
  ErrorStats st;
  auto check = [&](float x) { st.add(ulp_error(rvp::math::acos(x), std::acos(static_cast<double>(x))), x); };
  sweep_range(-1.0f, 1.0f, 31u, check);
  report("acos", st);
  EXPECT_LE(st.max_ulp, kAcosMaxUlp) << "worst x = " << st.worst_x;
}

TEST(MathInverseTrig, SpecialValues) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float pi = static_cast<float>(3.141592653589793);
  const float pio2 = static_cast<float>(1.5707963267948966);
  const float pio4 = static_cast<float>(0.7853981633974483);
  const float tpio4 = static_cast<float>(2.356194490192345);
  // atan
  EXPECT_TRUE(is_canonical_nan(rvp::math::atan(nan)));
  EXPECT_EQ(rvp::math::atan(inf), pio2);
  EXPECT_EQ(rvp::math::atan(-inf), -pio2);
  EXPECT_EQ(bits(rvp::math::atan(-0.0f)), 0x80000000u);
  EXPECT_EQ(rvp::math::atan(1.0f), pio4);
  const float denorm = from_bits(0x00000321u);
  EXPECT_EQ(bits(rvp::math::atan(denorm)), bits(denorm));
  // atan2, C99 F.9.1.4
  EXPECT_TRUE(is_canonical_nan(rvp::math::atan2(nan, 1.0f)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::atan2(1.0f, nan)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::atan2(-nan, -nan)));
  EXPECT_EQ(bits(rvp::math::atan2(0.0f, 0.0f)), 0u);
  EXPECT_EQ(bits(rvp::math::atan2(-0.0f, 0.0f)), 0x80000000u);
  EXPECT_EQ(rvp::math::atan2(0.0f, -0.0f), pi);
  EXPECT_EQ(rvp::math::atan2(-0.0f, -0.0f), -pi);
  EXPECT_EQ(rvp::math::atan2(0.0f, -1.0f), pi);
  EXPECT_EQ(rvp::math::atan2(-0.0f, -1.0f), -pi);
  EXPECT_EQ(bits(rvp::math::atan2(-0.0f, 1.0f)), 0x80000000u);
  EXPECT_EQ(rvp::math::atan2(1.0f, 0.0f), pio2);
  EXPECT_EQ(rvp::math::atan2(-1.0f, -0.0f), -pio2);
  EXPECT_EQ(rvp::math::atan2(inf, inf), pio4);
  EXPECT_EQ(rvp::math::atan2(-inf, inf), -pio4);
  EXPECT_EQ(rvp::math::atan2(inf, -inf), tpio4);
  EXPECT_EQ(rvp::math::atan2(-inf, -inf), -tpio4);
  EXPECT_EQ(rvp::math::atan2(inf, 5.0f), pio2);
  EXPECT_EQ(rvp::math::atan2(-inf, -5.0f), -pio2);
  EXPECT_EQ(bits(rvp::math::atan2(5.0f, inf)), 0u);
  EXPECT_EQ(bits(rvp::math::atan2(-5.0f, inf)), 0x80000000u);
  EXPECT_EQ(rvp::math::atan2(5.0f, -inf), pi);
  EXPECT_EQ(rvp::math::atan2(-5.0f, -inf), -pi);
  EXPECT_EQ(rvp::math::atan2(1.0f, 1.0f), pio4);
  EXPECT_EQ(rvp::math::atan2(1.0f, -1.0f), tpio4);
  EXPECT_EQ(rvp::math::atan2(denorm, 1.0f), denorm);
  // asin / acos
  for (float x : {nan, inf, -inf, 1.0000001f, -1.0000001f, 2.0f, -1e30f}) {
    EXPECT_TRUE(is_canonical_nan(rvp::math::asin(x))) << x;
    EXPECT_TRUE(is_canonical_nan(rvp::math::acos(x))) << x;
  }
  EXPECT_EQ(rvp::math::asin(1.0f), pio2);
  EXPECT_EQ(rvp::math::asin(-1.0f), -pio2);
  EXPECT_EQ(bits(rvp::math::asin(-0.0f)), 0x80000000u);
  EXPECT_EQ(bits(rvp::math::asin(denorm)), bits(denorm));
  EXPECT_EQ(bits(rvp::math::acos(1.0f)), 0u);
  EXPECT_EQ(rvp::math::acos(-1.0f), pi);
  EXPECT_EQ(rvp::math::acos(0.0f), pio2);
  EXPECT_EQ(rvp::math::acos(-0.0f), pio2);
}

}  // namespace
}  // namespace rvp::math::test
