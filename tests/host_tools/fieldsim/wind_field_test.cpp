#include "host_tools/fieldsim/wind_field.hpp"

#include <gtest/gtest.h>

namespace rvp::fieldsim {
namespace {

TEST(WindField, DirectionIsWhereTheWindComesFrom) {
  const Eigen::Vector3d from_north = wind_from_direction(5.0, 0.0);
  EXPECT_LT(from_north.x(), -4.9);  // blows south
  const Eigen::Vector3d from_east = wind_from_direction(5.0, 90.0);
  EXPECT_LT(from_east.y(), -4.9);   // blows west
}

WindConfig turbulent() {
  WindConfig c;
  c.speed_mps = 6.0;
  c.from_dir_deg = 30.0;
  c.turbulence_mps = 1.5;
  c.gusts.push_back(GustProfile{10.0, 1.0, 2.0, 1.0, 8.0, 90.0});
  return c;
}

TEST(WindField, SameSeedSameWindWhateverTheCallPattern) {
  WindField a(turbulent(), 42);
  WindField b(turbulent(), 42);
  // b is queried far less often (a vehicle that ticks differently): the sequence is a function of
  // time only.
  for (int i = 0; i <= 8000; ++i) {
    const double t = i * 0.0025;
    const Eigen::Vector3d wa = a.sample(t);
    if (i % 37 == 0) {
      const Eigen::Vector3d wb = b.sample(t);
      ASSERT_EQ(wa, wb) << "t=" << t;
    }
  }
}

TEST(WindField, DifferentSeedDifferentTurbulence) {
  WindField a(turbulent(), 1);
  WindField b(turbulent(), 2);
  double diff = 0.0;
  for (int i = 0; i < 4000; ++i) diff += (a.sample(i * 0.0025) - b.sample(i * 0.0025)).norm();
  EXPECT_GT(diff / 4000.0, 0.2);
}

TEST(WindField, TurbulenceHasTheRequestedStrengthAndGustAdds) {
  WindConfig c = turbulent();
  c.gusts.clear();
  WindField w(c, 9);
  const Eigen::Vector3d steady = wind_from_direction(6.0, 30.0);
  double sum2 = 0.0;
  const int n = 400 * 600;
  for (int i = 0; i < n; ++i) sum2 += (w.sample(i * 0.0025) - steady).head<2>().squaredNorm();
  const double sigma = std::sqrt(sum2 / n / 2.0);
  EXPECT_GT(sigma, 0.7);
  EXPECT_LT(sigma, 2.5);

  WindConfig g;
  g.gusts.push_back(GustProfile{10.0, 1.0, 2.0, 1.0, 8.0, 90.0});
  WindField gust(g, 9);
  EXPECT_LT(gust.sample(5.0).norm(), 1e-12);
  EXPECT_NEAR(gust.sample(12.0).y(), -8.0, 1e-9);
  EXPECT_LT(gust.sample(20.0).norm(), 1e-12);
}

}  // namespace
}  // namespace rvp::fieldsim
