// ImuIntervalMean (core/logger/imu_interval_mean.hpp): the IMU a RawSensors record carries is the
// mean of the readings since the last logged record, so integrating it over those ticks gives the
// interval's delta angle / delta velocity; a single reading passes through bit for bit.
#include "core/logger/imu_interval_mean.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace rvp::core {
namespace {

ImuSample imu(float g, float a) {
  ImuSample s{};
  for (int i = 0; i < 3; ++i) {
    s.gyro_body_radps[i] = g * static_cast<float>(i + 1);
    s.accel_body_mps2[i] = a - static_cast<float>(i);
  }
  return s;
}

TEST(ImuIntervalMean, RecordCarriesTheMeanOfTheReadingsSinceTheLastRestart) {
  ImuIntervalMean m;
  m.add(imu(0.5f, -9.0f));
  m.add(imu(1.5f, -10.0f));
  m.add(imu(-0.5f, -11.0f));
  float g[3] = {}, a[3] = {};
  m.write_mean(g, a);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(g[i], 0.5f * static_cast<float>(i + 1));
    EXPECT_FLOAT_EQ(a[i], -10.0f - static_cast<float>(i));
  }
  m.restart();
  EXPECT_EQ(m.count(), 0u);
  m.add(imu(2.0f, 1.0f));
  m.write_mean(g, a);
  EXPECT_FLOAT_EQ(g[2], 6.0f);  // the readings before the restart are gone
}

TEST(ImuIntervalMean, OneReadingIsPassedThroughBitForBit) {
  ImuIntervalMean m;
  ImuSample s = imu(0.123456f, 9.87654f);
  s.gyro_body_radps[1] = -0.0f;  // 0 + -0.0 would be +0.0 (and encode differently)
  m.add(s);
  float g[3] = {}, a[3] = {};
  m.write_mean(g, a);
  EXPECT_EQ(std::memcmp(g, s.gyro_body_radps, sizeof g), 0);
  EXPECT_EQ(std::memcmp(a, s.accel_body_mps2, sizeof a), 0);
}

TEST(ImuIntervalMean, NoReadingLeavesTheRecordsInstantaneousReading) {
  ImuIntervalMean m;
  float g[3] = {1.0f, 2.0f, 3.0f}, a[3] = {4.0f, 5.0f, 6.0f};
  m.write_mean(g, a);
  EXPECT_EQ(g[1], 2.0f);
  EXPECT_EQ(a[2], 6.0f);
}

}  // namespace
}  // namespace rvp::core
