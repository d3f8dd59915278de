// RecordedSensors: a slow sensor keeps its last recorded reading through records that do not
// carry it (as the vehicle's sensor frame holds it), fresh only at the record that does. A compass
// reset to zeros between its records would, with a calibration offset added, read as a field
// along the offset.
#include "host_tools/replay/recorded_sensors.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rvp::replay
