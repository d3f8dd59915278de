// Estimator: convergence on synthetic sensor data, source switching, GPS glitch gate vs. slow
// spoofing drift.
#include "core/control/estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_plants.hpp"

namespace rvp::core {
namespace {

using testing::SensorNoise;
using testing::SensorSim;

// Truth moving at constant NED velocity, level attitude with the given yaw.
struct Truth {
  double pos[3] = {0, 0, -10};
  double vel[3] = {0, 0, 0};
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double w[3] = {0, 0, 0};
  double acc[3] = {0, 0, 0};
  void step(double dt) { for (int i = 0; i < 3; ++i) pos[i] += vel[i] * dt; }
};

struct Rig {
  Truth truth;
  SensorSim sensors;
  Estimator est;
  uint64_t t_us = 0;
  // Sensor errors on top of the noise: constant gyro bias, compass hard iron, accel offset.
  float gyro_bias[3] = {0, 0, 0}, hard_iron[3] = {0, 0, 0}, accel_offset[3] = {0, 0, 0};
  explicit Rig(unsigned seed = 1, SensorNoise n = SensorNoise{}) : sensors(seed, n) {}
  void run(double s) {
    const int n = static_cast<int>(s * 400);
    for (int i = 0; i < n; ++i) {
      SensorFrame f = sensors.make(t_us, truth.pos, truth.vel, truth.R, truth.w, truth.acc);
      for (int k = 0; k < 3; ++k) {
        f.imu.gyro_body_radps[k] += gyro_bias[k];
        f.imu.accel_body_mps2[k] += accel_offset[k];
        f.mag.field_body_ga[k] += hard_iron[k];
      }
      est.update(f, 0.0025f);
      truth.step(0.0025);
      t_us += 2500;
    }
  }
  double pos_err() const {
    const float* p = est.state().pos_ned_m;
    return std::sqrt(std::pow(p[0] - truth.pos[0], 2) + std::pow(p[1] - truth.pos[1], 2));
  }
};

TEST(Estimator, ConvergesAtRestWithNoise) {
  Rig r;
  const double yaw = 0.7, c = std::cos(yaw), s = std::sin(yaw);
  const double R[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
  for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) r.truth.R[i][j] = R[i][j];
  r.run(20.0);
  const VehicleState& st = r.est.state();
  EXPECT_LT(r.pos_err(), 0.6);
  EXPECT_NEAR(st.pos_ned_m[2], -10.0f, 0.4f);
  EXPECT_NEAR(st.euler_rad[0], 0.0f, 0.02f);
  EXPECT_NEAR(st.euler_rad[1], 0.0f, 0.02f);
  EXPECT_NEAR(st.euler_rad[2], 0.7f, 0.03f);
  EXPECT_LT(std::fabs(st.vel_ned_mps[0]) + std::fabs(st.vel_ned_mps[1]), 0.3f);
}

TEST(Estimator, InitialTiltFromAccelerometer) {
  Rig r;
  const double a = 0.3, c = std::cos(a), s = std::sin(a);  // rolled 0.3 rad
  const double R[3][3] = {{1, 0, 0}, {0, c, -s}, {0, s, c}};
  for (int i = 0; i < 3; ++i) for (int j = 0; j < 3; ++j) r.truth.R[i][j] = R[i][j];
  r.run(5.0);
  EXPECT_NEAR(r.est.state().euler_rad[0], 0.3f, 0.02f);
}

TEST(Estimator, TracksConstantVelocityDespiteGpsLatency) {
  Rig r(3);
  r.truth.vel[0] = 5.0;
  r.truth.vel[1] = -2.0;
  r.run(30.0);
  EXPECT_LT(r.pos_err(), 0.8);
  EXPECT_NEAR(r.est.state().vel_ned_mps[0], 5.0f, 0.2f);
  EXPECT_NEAR(r.est.state().vel_ned_mps[1], -2.0f, 0.2f);
}

TEST(Estimator, GpsOffDriftsGpsOnStaysBounded) {
  SensorNoise n;
  n.accel = 0.05f;
  Rig on(5, n), off(5, n);
  on.run(10.0);
  off.run(10.0);
  EstimatorSources no_gps;
  no_gps.gps = false;
  off.est.set_sources(no_gps);
  // A small accelerometer bias the filter cannot see without GPS.
  on.truth.acc[0] = 0.0;
  off.truth.acc[0] = 0.0;
  for (int i = 0; i < 60 * 400; ++i) {
    SensorFrame f_on = on.sensors.make(on.t_us, on.truth.pos, on.truth.vel, on.truth.R, on.truth.w, on.truth.acc);
    SensorFrame f_off = off.sensors.make(off.t_us, off.truth.pos, off.truth.vel, off.truth.R, off.truth.w, off.truth.acc);
    f_on.imu.accel_body_mps2[0] += 0.05f;
    f_off.imu.accel_body_mps2[0] += 0.05f;
    on.est.update(f_on, 0.0025f);
    off.est.update(f_off, 0.0025f);
    on.t_us += 2500;
    off.t_us += 2500;
  }
  EXPECT_LT(on.pos_err(), 1.0);
  EXPECT_GT(off.pos_err(), 5.0);
  // Re-enabling GPS pulls the estimate back (through the glitch-reset path if needed).
  off.est.set_sources(EstimatorSources{});
  off.run(15.0);
  EXPECT_LT(off.pos_err(), 1.5);
}

TEST(Estimator, RejectsGpsJumpButFollowsSlowSpoofingDrift) {
  Rig jump(7), drift(7);
  jump.run(10.0);
  drift.run(10.0);
  const uint32_t rejected_before = jump.est.status().gps_rejected;
  jump.sensors.gps_offset[0] = 30.0;  // sudden 30 m jump
  jump.run(2.0);
  EXPECT_GT(jump.est.status().gps_rejected, rejected_before);
  EXPECT_LT(jump.pos_err(), 1.5);  // estimate stayed with the truth
  // Gradual spoofing: offset growing at 0.5 m/s for 20 s -> 10 m.
  for (int k = 0; k < 200; ++k) {
    drift.sensors.gps_offset[1] += 0.05;
    drift.run(0.1);
  }
  EXPECT_GT(drift.est.state().pos_ned_m[1] - drift.truth.pos[1], 8.0);  // dragged with the spoof
  EXPECT_EQ(drift.est.status().gps_resets, 0u);
}

TEST(Estimator, BaroOnlyHeightWhenGpsOff) {
  Rig r(9);
  EstimatorSources s;
  s.gps = false;
  s.rangefinder = false;
  r.est.set_sources(s);
  r.truth.pos[2] = -25.0;
  r.run(10.0);
  EXPECT_NEAR(r.est.state().pos_ned_m[2], -25.0f, 0.5f);
}

TEST(Estimator, StationaryAlignmentLearnsTheGyroBias) {
  Rig r(11);
  const float bias[3] = {0.004f, -0.003f, 0.005f};
  for (int k = 0; k < 3; ++k) r.gyro_bias[k] = bias[k];
  r.run(1.0);  // standing still until "arming", as the field simulator's vehicles do
  r.est.end_alignment();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.est.gyro_bias_radps()[k], bias[k], 0.0005f) << "axis " << k;
  r.run(10.0);  // the integral term alone would leave bias / kp = ~1 deg for tens of seconds
  EXPECT_NEAR(r.est.state().euler_rad[0], 0.0f, 0.004f);
  EXPECT_NEAR(r.est.state().euler_rad[1], 0.0f, 0.004f);
  EXPECT_NEAR(r.est.state().euler_rad[2], 0.0f, 0.008f);
}

// A hard-iron offset across the horizontal field turns the heading; COMPASS_OFS (config
// mag_offset_ga = -hard iron) removes it, and INS_ACCOFFS the tilt of an accelerometer offset.
TEST(Estimator, CalibrationOffsetsRemoveHeadingAndTiltErrors) {
  Rig raw(13), cal(13);
  for (Rig* r : {&raw, &cal}) {
    r->hard_iron[1] = 0.02f;      // ~5.7 deg on a 0.2 Ga horizontal field
    r->accel_offset[0] = 0.15f;   // ~0.9 deg of pitch
  }
  EstimatorConfig c = cal.est.config();
  c.mag_offset_ga[1] = -0.02f;
  c.accel_offset_mps2[0] = 0.15f;
  cal.est.set_config(c);
  raw.run(20.0);
  cal.run(20.0);
  EXPECT_GT(std::fabs(raw.est.state().euler_rad[2]), 0.07f);
  EXPECT_GT(std::fabs(raw.est.state().euler_rad[1]), 0.01f);
  EXPECT_NEAR(cal.est.state().euler_rad[2], 0.0f, 0.01f);
  EXPECT_NEAR(cal.est.state().euler_rad[1], 0.0f, 0.004f);
}

}  // namespace
}  // namespace rvp::core
