// core/math/exp_log.hpp: error sweeps against double std::exp/std::log, special values.
#include "core/math/exp_log.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/math/basic.hpp"
#include "tests/core/math/ulp_check.hpp"

namespace rvp::math::test {
namespace {

TEST(MathExpLog, ExpWithinBound) {
  ErrorStats st;
  auto check = [&](float x) { st.add(ulp_error(rvp::math::exp(x), std::exp(static_cast<double>(x))), x); };
  // Whole interesting range: from total underflow to overflow (subnormal results included).
  sweep_range(-104.0f, 89.0f, 41u, check);
  sweep_range(-1.0f, 1.0f, 42u, check);
  report("exp", st);
  EXPECT_LE(st.max_ulp, kExpMaxUlp) << "worst x = " << st.worst_x;
}

TEST(MathExpLog, LogWithinBound) {
  ErrorStats st;
  auto check = [&](float x) { st.add(ulp_error(rvp::math::log(x), std::log(static_cast<double>(x))), x); };
  // Every positive finite float (subnormals included), plus a dense grid around 1.
  sweep_range(std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max(), 51u, check);
  sweep_range(0.5f, 2.0f, 52u, check);
  report("log", st);
  EXPECT_LE(st.max_ulp, kLogMaxUlp) << "worst x = " << st.worst_x;
}

TEST(MathExpLog, ExpSpecialValues) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(is_canonical_nan(rvp::math::exp(nan)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::exp(-nan)));
  EXPECT_EQ(rvp::math::exp(inf), inf);
  EXPECT_EQ(bits(rvp::math::exp(-inf)), 0u);
  EXPECT_EQ(rvp::math::exp(0.0f), 1.0f);
  EXPECT_EQ(rvp::math::exp(-0.0f), 1.0f);
  EXPECT_EQ(rvp::math::exp(1.0f), static_cast<float>(2.718281828459045));
  // Overflow threshold: the largest x with a finite result and the next float up.
  const float last_finite = 88.72283172607421875f;
  EXPECT_TRUE(std::isfinite(rvp::math::exp(last_finite)));
  EXPECT_EQ(rvp::math::exp(88.7228470f), inf);
  EXPECT_EQ(rvp::math::exp(1000.0f), inf);
  // Underflow: subnormal results, then +0.
  EXPECT_GT(rvp::math::exp(-100.0f), 0.0f);
  EXPECT_LT(rvp::math::exp(-100.0f), std::numeric_limits<float>::min());
  EXPECT_EQ(rvp::math::exp(-103.0f), static_cast<float>(std::exp(-103.0)));
  EXPECT_EQ(bits(rvp::math::exp(-110.0f)), 0u);
  EXPECT_EQ(bits(rvp::math::exp(-1e30f)), 0u);
}

TEST(MathExpLog, LogSpecialValues) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(is_canonical_nan(rvp::math::log(nan)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::log(-1.0f)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::log(-inf)));
  EXPECT_TRUE(is_canonical_nan(rvp::math::log(-from_bits(1u))));
  EXPECT_EQ(rvp::math::log(0.0f), -inf);
  EXPECT_EQ(rvp::math::log(-0.0f), -inf);
  EXPECT_EQ(rvp::math::log(inf), inf);
  EXPECT_EQ(bits(rvp::math::log(1.0f)), 0u);
  EXPECT_EQ(rvp::math::log(from_bits(1u)), static_cast<float>(std::log(std::ldexp(1.0, -149))));
  EXPECT_EQ(rvp::math::log(std::numeric_limits<float>::max()),
            static_cast<float>(std::log(static_cast<double>(std::numeric_limits<float>::max()))));
}

TEST(MathExpLog, ExpLogRoundTrip) {
  // log(exp(x)) stays within a few ulps of x on the controller range: catches a gross
  // mismatch between the two reductions.
  for (int i = -8000; i <= 8000; ++i) {
    const float x = static_cast<float>(i) * 0.01f;
    const float y = rvp::math::log(rvp::math::exp(x));
    EXPECT_NEAR(y, x, 4e-7f * std::max(1.0f, std::fabs(x)) + 1e-7f) << x;
  }
}

}  // namespace
}  // namespace rvp::math::test
