// RecordedSensors: a slow sensor keeps its last recorded reading through records that do not
// carry it (as the vehicle's sensor frame holds it), fresh only at the record that does. A compass
// reset to zeros between its records would, with a calibration offset added, read as a field
// along the offset.
#include "host_tools/replay/recorded_sensors.hpp"

#include <gtest/gtest.h>

#include "core/model/quad_model.hpp"

namespace rvp::replay {
namespace {

TEST(RecordedSensors, SlowSensorsHoldTheirLastReadingBetweenTheirRecords) {
  std::vector<RawSensorSample> raw(3);
  raw[0].t_us = 0;
  raw[0].has_mag = raw[0].has_baro = true;
  raw[0].frame.mag.fresh = raw[0].frame.baro.fresh = true;
  raw[0].frame.mag.field_body_ga[0] = 0.21f;
  raw[0].frame.mag.field_body_ga[2] = 0.43f;
  raw[0].frame.baro.alt_m = 12.5f;
  raw[1].t_us = 2500;  // IMU only
  raw[1].frame.imu.accel_body_mps2[2] = -9.7f;
  raw[2].t_us = 5000;
  raw[2].has_mag = true;
  raw[2].frame.mag.fresh = true;
  raw[2].frame.mag.field_body_ga[0] = 0.2f;
  RecordedSensors rs(raw);
  EXPECT_TRUE(rs.at(0).mag.fresh);
  const rvp::core::SensorFrame f1 = rs.at(2500);
  EXPECT_FALSE(f1.mag.fresh);
  EXPECT_FALSE(f1.baro.fresh);
  EXPECT_FLOAT_EQ(f1.mag.field_body_ga[0], 0.21f);
  EXPECT_FLOAT_EQ(f1.mag.field_body_ga[2], 0.43f);
  EXPECT_FLOAT_EQ(f1.baro.alt_m, 12.5f);
  EXPECT_FLOAT_EQ(f1.imu.accel_body_mps2[2], -9.7f);
  const rvp::core::SensorFrame f2 = rs.at(5000);
  EXPECT_TRUE(f2.mag.fresh);
  EXPECT_FLOAT_EQ(f2.mag.field_body_ga[0], 0.2f);
  EXPECT_FLOAT_EQ(f2.baro.alt_m, 12.5f);  // still the record-0 reading
  EXPECT_FALSE(rs.at(7500).mag.fresh);    // held between records, not fresh again
}

// A record's IMU is the mean over the ticks since the record before (the logger's
// ImuIntervalMean): the ticks between two records read the later record's IMU, so the replay
// integrates the logged delta angle; before the first record the IMU is at rest, past the last
// its IMU holds.
TEST(RecordedSensors, ImuOfARecordCoversTheTicksSinceTheRecordBefore) {
  std::vector<RawSensorSample> raw(2);
  raw[0].t_us = 2500;
  raw[0].frame.imu.gyro_body_radps[0] = 0.1f;
  raw[1].t_us = 10000;  // mean over the three ticks 5000, 7500, 10000
  raw[1].frame.imu.gyro_body_radps[0] = 0.7f;
  RecordedSensors rs(raw);
  EXPECT_FLOAT_EQ(rs.at(0).imu.gyro_body_radps[0], 0.0f);
  EXPECT_FLOAT_EQ(rs.at(0).imu.accel_body_mps2[2], -rvp::core::model::kGravityMps2);
  EXPECT_FLOAT_EQ(rs.at(2500).imu.gyro_body_radps[0], 0.1f);
  float angle = 0.0f;
  for (uint64_t t = 5000; t <= 10000; t += 2500) angle += rs.at(t).imu.gyro_body_radps[0] * 0.0025f;
  EXPECT_FLOAT_EQ(angle, 3.0f * 0.7f * 0.0025f);
  EXPECT_FLOAT_EQ(rs.at(12500).imu.gyro_body_radps[0], 0.7f);
}

}  // namespace
}  // namespace rvp::replay
