// core/math/hyperbolic.hpp: tanh error sweep against double std::tanh, special values.
#include "core/math/hyperbolic.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/math/basic.hpp"
#include "tests/core/math/ulp_check.hpp"

namespace rvp::math::test {
namespace {

TEST(MathHyperbolic, TanhWithinBound) {
  ErrorStats st;
  auto check = [&](float x) { st.add(ulp_error(rvp::math::tanh(x), std::tanh(static_cast<double>(x))), x); };
  sweep_range(-std::numeric_limits<float>::max(), std::numeric_limits<float>::max(), 61u, check);
  sweep_range(-10.0f, 10.0f, 62u, check);
  report("tanh", st);
  EXPECT_LE(st.max_ulp, kTanhMaxUlp) << "worst x = " << st.worst_x;
}

TEST(MathHyperbolic, TanhSpecialValues) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(is_canonical_nan(rvp::math::tanh(std::numeric_limits<float>::quiet_NaN())));
  EXPECT_EQ(rvp::math::tanh(inf), 1.0f);
  EXPECT_EQ(rvp::math::tanh(-inf), -1.0f);
  EXPECT_EQ(bits(rvp::math::tanh(-0.0f)), 0x80000000u);
  EXPECT_EQ(bits(rvp::math::tanh(from_bits(5u))), 5u);
  EXPECT_EQ(rvp::math::tanh(20.0f), 1.0f);
  // Monotone non-decreasing across the branch points (a saturation must never step backwards).
  for (float b : {0x1p-12f, 0.55f, 9.1f}) {
    float prev = rvp::math::tanh(from_bits(bits(b) - 64u));
    for (std::uint32_t u = bits(b) - 63u; u < bits(b) + 64u; ++u) {
      const float v = rvp::math::tanh(from_bits(u));
      EXPECT_GE(v, prev) << from_bits(u);
      prev = v;
    }
  }
}

}  // namespace
}  // namespace rvp::math::test
