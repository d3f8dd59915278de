// SensorSynthesiser: what the replayed vehicle's rangefinder reads. The estimator fuses it as
// height above the plane D = 0 (core/control/estimator.cpp), so that is the plane it measures to.
#include "host_tools/replay/sensor_synthesiser.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rvp::replay {
namespace {

// The rangefinder reading of a vehicle held at `s` (20 Hz at 400 Hz: due again on tick 20).
rvp::core::SensorFrame range_reading(const rvp::core::VehicleState& s) {
  SensorSynthesiser synth(SynthConfig{}, 400);
  const float accel[3] = {0.0f, 0.0f, 0.0f};
  rvp::core::SensorFrame f{};
  for (uint64_t tick = 0; tick <= 20; ++tick) f = synth.synthesise(tick, tick * 2500u, s, accel);
  EXPECT_TRUE(f.range.fresh);
  return f;
}

TEST(SensorSynthesiser, RangefinderAtRestReadsTheHeightAboveThePlaneTheEstimatorAssumes) {
  // Resting on its legs, the quad's estimate sits 0.13 m above D = 0: a real rangefinder reads
  // 0.13 m there, and so must the replayed one (it read 0 when measured from the rest height).
  rvp::core::VehicleState rest{};
  rest.pos_ned_m[2] = -0.13f;
  const rvp::core::SensorFrame f = range_reading(rest);
  EXPECT_TRUE(f.range.healthy);
  EXPECT_NEAR(f.range.dist_m, 0.13f, 1e-6f);
  rvp::core::VehicleState up = rest;
  up.pos_ned_m[2] = -4.0f;
  EXPECT_NEAR(range_reading(up).range.dist_m, 4.0f, 1e-5f);
}

TEST(SensorSynthesiser, RangefinderTiltedBeyondSixtyDegreesHasNoReading) {
  rvp::core::VehicleState s{};
  s.pos_ned_m[2] = -2.0f;
  s.euler_rad[0] = 0.9f;  // 51.6 deg: the beam still hits, slant range h / cos
  rvp::core::SensorFrame f = range_reading(s);
  EXPECT_TRUE(f.range.healthy);
  EXPECT_NEAR(f.range.dist_m, 2.0f / std::cos(0.9f), 1e-4f);
  s.euler_rad[0] = 1.1f;  // 63 deg
  f = range_reading(s);
  EXPECT_FALSE(f.range.healthy);
}

TEST(SensorSynthesiser, SlowSensorsComeAtTheirRateWhenItDoesNotDivideTheLoop) {
  // The rover: a 20 Hz barometer on a 50 Hz loop gives 20 readings a second (every 2.5 ticks
  // on average), not 25.
  SensorSynthesiser synth(SynthConfig{}, 50);
  const rvp::core::VehicleState s{};
  const float accel[3] = {0.0f, 0.0f, 0.0f};
  int baro = 0, gps = 0, mag = 0;
  for (uint64_t tick = 0; tick < 500; ++tick) {  // 10 s
    const rvp::core::SensorFrame f = synth.synthesise(tick, tick * 20000u, s, accel);
    baro += f.baro.fresh ? 1 : 0;
    gps += f.gps.fresh ? 1 : 0;
    mag += f.mag.fresh ? 1 : 0;
  }
  EXPECT_EQ(baro, 200);
  EXPECT_EQ(gps, 50);
  EXPECT_EQ(mag, 500);
}

TEST(SensorSynthesiser, GpsOfAReplayStartingLateIsNeverTheOriginItHasNoHistoryFor) {
  // An imported log's replay starts at its first record's tick (here 40 s in, 1 km north) with
  // GPS_DELAY_MS 150 ms = 60 ticks of history not yet filled: the first fixes are the first
  // state, as the delay would have held it, not (0, 0, 0).
  SensorSynthesiser synth(SynthConfig{}, 400);
  synth.set_param("GPS_DELAY_MS", 150.0f);
  const float accel[3] = {0.0f, 0.0f, 0.0f};
  const uint64_t tick0 = 16000;
  int fixes = 0;
  for (uint64_t k = 0; k < 200; ++k) {
    rvp::core::VehicleState s{};
    s.pos_ned_m[0] = 1000.0f + 0.01f * static_cast<float>(k);  // 4 m/s north
    s.pos_ned_m[2] = -30.0f;
    const rvp::core::SensorFrame f = synth.synthesise(tick0 + k, (tick0 + k) * 2500u, s, accel);
    if (!f.gps.fresh) continue;
    ++fixes;
    const float delayed_k = k < 60 ? 0.0f : static_cast<float>(k - 60);
    EXPECT_NEAR(f.gps.pos_ned_m[0], 1000.0f + 0.01f * delayed_k, 1e-3f) << "tick " << k;
    EXPECT_NEAR(f.gps.pos_ned_m[2], -30.0f, 1e-6f) << "tick " << k;
  }
  EXPECT_GE(fixes, 2);
}

}  // namespace
}  // namespace rvp::replay
