// percentile (nearest rank) and upper_median: the normal bands of the threshold baselines and the
// medians of the start-time and side-slip analyses.
#include "host_tools/forensics/percentile.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace rvp::forensics {
namespace {

std::vector<double> one_to(int n) {
  std::vector<double> v(static_cast<size_t>(n));
  std::iota(v.begin(), v.end(), 1.0);
  std::reverse(v.begin(), v.end());  // order must not matter
  return v;
}

TEST(Percentile, IsTheNearestRankNotTheNextOne) {
  // ceil(0.99 * 100) = 99: the 99th smallest, not the maximum (short samples such as 5 Hz GPS
  // fixes had their "99th percentile" normal band at the maximum).
  EXPECT_EQ(percentile(one_to(100), 0.99), 99.0);
  EXPECT_EQ(percentile(one_to(1000), 0.99), 990.0);
  EXPECT_EQ(percentile(one_to(10), 0.5), 5.0);
  EXPECT_EQ(percentile(one_to(7), 1.0), 7.0);
  EXPECT_EQ(percentile(one_to(7), 0.0), 1.0);
  EXPECT_EQ(percentile({}, 0.5), 0.0);
}

TEST(Percentile, UpperMedianTakesTheUpperOfTheTwoMiddleValues) {
  EXPECT_EQ(upper_median(one_to(10)), 6.0);
  EXPECT_EQ(upper_median(one_to(9)), 5.0);
  EXPECT_EQ(upper_median({}), 0.0);
}

}  // namespace
}  // namespace rvp::forensics
