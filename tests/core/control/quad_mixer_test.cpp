// QuadMixer: motor directions, saturation priorities, output range.
#include "core/control/quad_mixer.hpp"

#include <gtest/gtest.h>

namespace rvp::core {
namespace {

TEST(QuadMixer, EqualThrustWithoutTorque) {
  QuadMixer m;
  const ActuatorCommand c = m.mix(0.0f, 0.0f, 0.0f, 0.5f);
  for (int i = 1; i < 4; ++i) EXPECT_FLOAT_EQ(c.motor[i], c.motor[0]);
  EXPECT_FALSE(m.limits().roll_pitch);
  EXPECT_GT(c.motor[0], 0.15f);
  EXPECT_LT(c.motor[0], 0.95f);
}

TEST(QuadMixer, TorqueDirectionsFollowArduPilotXOrder) {
  QuadMixer m;
  m.mix(0.1f, 0.0f, 0.0f, 0.5f);  // roll right: left motors (2 BL, 3 FL) up
  EXPECT_GT(m.thrust()[1], m.thrust()[0]);
  EXPECT_GT(m.thrust()[2], m.thrust()[3]);
  m.mix(0.0f, 0.1f, 0.0f, 0.5f);  // pitch up: front motors (1 FR, 3 FL) up
  EXPECT_GT(m.thrust()[0], m.thrust()[1]);
  EXPECT_GT(m.thrust()[2], m.thrust()[3]);
  m.mix(0.0f, 0.0f, 0.1f, 0.5f);  // yaw right: CCW motors (1, 2) up
  EXPECT_GT(m.thrust()[0], m.thrust()[2]);
  EXPECT_GT(m.thrust()[1], m.thrust()[3]);
}

TEST(QuadMixer, RollPitchHavePriorityOverYaw) {
  QuadMixer m;
  m.mix(0.7f, 0.0f, 1.0f, 0.5f);
  EXPECT_TRUE(m.limits().yaw);
  EXPECT_FALSE(m.limits().roll_pitch);
  // Roll differential survives in full (left pair minus right pair = 2 * roll).
  EXPECT_NEAR((m.thrust()[1] + m.thrust()[2]) - (m.thrust()[0] + m.thrust()[3]), 2.0f * 0.7f, 1e-3f);
  // Beyond 1 - MOT_YAW_HEADROOM, roll/pitch are scaled to leave yaw its reserved authority.
  m.mix(0.95f, 0.0f, 1.0f, 0.5f);
  EXPECT_TRUE(m.limits().roll_pitch);
  EXPECT_NEAR((m.thrust()[1] + m.thrust()[2]) - (m.thrust()[0] + m.thrust()[3]), 2.0f * 0.8f, 1e-3f);
}

TEST(QuadMixer, AttitudeHasPriorityOverCollective) {
  QuadMixer m;
  m.mix(0.0f, 0.8f, 0.0f, 0.95f);
  EXPECT_TRUE(m.limits().throttle_upper);
  EXPECT_NEAR(m.thrust()[0] - m.thrust()[1], 0.8f, 1e-4f);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(m.thrust()[i], 0.0f);
    EXPECT_LE(m.thrust()[i], 1.0f);
  }
  m.mix(0.0f, 0.8f, 0.0f, 0.05f);
  EXPECT_TRUE(m.limits().throttle_lower);
  EXPECT_NEAR(m.thrust()[0] - m.thrust()[1], 0.8f, 1e-4f);
}

TEST(QuadMixer, ExcessiveRollPitchIsScaledAndFlagged) {
  QuadMixer m;
  m.mix(1.0f, 1.0f, 0.0f, 0.5f);
  EXPECT_TRUE(m.limits().roll_pitch);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(m.thrust()[i], 0.0f);
    EXPECT_LE(m.thrust()[i], 1.0f);
  }
}

TEST(QuadMixer, ThrustCurveInverseMapsEnds) {
  QuadMixer m;
  EXPECT_FLOAT_EQ(m.actuator_from_thrust(0.0f), 0.15f);
  EXPECT_FLOAT_EQ(m.actuator_from_thrust(1.0f), 0.95f);
  const ActuatorCommand idle = m.idle(0.1f);
  EXPECT_FLOAT_EQ(idle.motor[3], 0.1f);
}

}  // namespace
}  // namespace rvp::core
