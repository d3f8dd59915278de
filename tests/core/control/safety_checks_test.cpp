// Crash check, rover crash/blocked check, land detector, thrust loss: timing and thresholds.
#include <gtest/gtest.h>

#include "core/control/crash_check.hpp"
#include "core/control/land_detector.hpp"
#include "core/control/rover_crash_check.hpp"
#include "core/control/thrust_loss_check.hpp"

namespace rvp::core {
namespace {

constexpr float kDt = 0.0025f;
constexpr float k40deg = 0.698f;

int ticks_until_trip(CrashCheck& cc, float att_err, float accel, int max_ticks) {
  for (int i = 0; i < max_ticks; ++i) {
    if (cc.update(true, false, true, att_err, accel, kDt)) return i + 1;
  }
  return -1;
}

TEST(CrashCheck, FiresAfterTwoSecondsNotBefore) {
  ParamTable t(Vehicle::kCopter);
  CrashCheck cc;
  cc.load_params(t);
  const int n = ticks_until_trip(cc, k40deg, 0.5f, 2000);
  ASSERT_GT(n, 0);
  EXPECT_GE(n, 799);
  EXPECT_LE(n, 801);
  EXPECT_TRUE(cc.tripped());
}

TEST(CrashCheck, HighAccelerationOrSmallErrorResetsTheTimer) {
  ParamTable t(Vehicle::kCopter);
  CrashCheck cc;
  cc.load_params(t);
  for (int i = 0; i < 700; ++i) EXPECT_FALSE(cc.update(true, false, true, k40deg, 0.5f, kDt));
  EXPECT_FALSE(cc.update(true, false, true, k40deg, 5.0f, kDt));  // moving: not crashed
  EXPECT_FLOAT_EQ(cc.timer_s(), 0.0f);
  for (int i = 0; i < 700; ++i) EXPECT_FALSE(cc.update(true, false, true, k40deg, 0.5f, kDt));
  EXPECT_FALSE(cc.update(true, false, true, 0.2f, 0.5f, kDt));  // 11 deg: fine
  EXPECT_EQ(ticks_until_trip(cc, 0.2f, 0.5f, 2000), -1);
}

TEST(CrashCheck, DisabledByFsCrashCheckZeroOrWhenLandedOrDisarmed) {
  ParamTable t(Vehicle::kCopter);
  ASSERT_EQ(t.set("FS_CRASH_CHECK", 0.0f), Status::kOk);
  CrashCheck cc;
  cc.load_params(t);
  EXPECT_EQ(ticks_until_trip(cc, 3.0f, 0.0f, 4000), -1);
  ParamTable d(Vehicle::kCopter);
  CrashCheck c2;
  c2.load_params(d);
  for (int i = 0; i < 4000; ++i) {
    EXPECT_FALSE(c2.update(true, /*landed=*/true, true, 3.0f, 0.0f, kDt));
    EXPECT_FALSE(c2.update(/*armed=*/false, false, true, 3.0f, 0.0f, kDt));
  }
}

TEST(CrashCheck, DefectiveThresholdOf180DegreesNeverFires) {
  ParamTable t(Vehicle::kCopter);
  ASSERT_EQ(t.set("FS_CRASH_ANGLE", 180.0f), Status::kOk);
  CrashCheck cc;
  cc.load_params(t);
  EXPECT_EQ(ticks_until_trip(cc, 3.14159f, 0.0f, 8000), -1);
}

TEST(RoverCrashCheck, BlockedFiresAfterTwoSeconds) {
  ParamTable t(Vehicle::kRover);
  RoverCrashCheck rc;
  rc.load_params(t);
  const float dt = 0.02f;
  int n = -1;
  for (int i = 0; i < 500 && n < 0; ++i) {
    if (rc.update(true, true, 0.0f, 0.0f, 0.01f, 0.0f, 0.4f, dt)) n = i + 1;
  }
  EXPECT_GE(n, 99);
  EXPECT_LE(n, 101);
}

TEST(RoverCrashCheck, MovingOrIdleThrottleIsNotBlocked) {
  ParamTable t(Vehicle::kRover);
  RoverCrashCheck rc;
  rc.load_params(t);
  for (int i = 0; i < 500; ++i) {
    EXPECT_FALSE(rc.update(true, true, 0.0f, 0.0f, 1.0f, 0.0f, 0.4f, 0.02f));   // moving
    EXPECT_FALSE(rc.update(true, true, 0.0f, 0.0f, 0.0f, 0.0f, 0.02f, 0.02f));  // throttle 2 %
  }
}

TEST(RoverCrashCheck, CrashAngleTripsImmediatelyOnlyWhenSet) {
  ParamTable t(Vehicle::kRover);
  RoverCrashCheck rc;
  rc.load_params(t);
  EXPECT_FALSE(rc.update(true, true, 1.0f, 0.0f, 1.0f, 0.0f, 0.4f, 0.02f));  // CRASH_ANGLE 0: off
  ASSERT_EQ(t.set("CRASH_ANGLE", 30.0f), Status::kOk);
  rc.load_params(t);
  EXPECT_TRUE(rc.update(true, true, 0.0f, 0.6f, 1.0f, 0.0f, 0.4f, 0.02f));
}

TEST(RoverCrashCheck, DefectiveSpeedThresholdNeverFires) {
  ParamTable t(Vehicle::kRover);
  ASSERT_EQ(t.set("CRASH_BLK_SPD", 0.0f), Status::kOk);
  RoverCrashCheck rc;
  rc.load_params(t);
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(rc.update(true, true, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.02f));
}

TEST(LandDetector, NeedsLowThrustAndStillnessForTheTriggerTime) {
  ParamTable t(Vehicle::kCopter);
  LandDetector ld;
  ld.load_params(t);
  ld.reset(false);
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(ld.update(0.0f, 0.4f, 0.4f, false, 0.2f, kDt));  // hover
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(ld.update(1.0f, 0.1f, 0.4f, false, 0.2f, kDt));  // falling
  int n = -1;
  for (int i = 0; i < 1000 && n < 0; ++i) {
    if (ld.update(0.05f, 0.1f, 0.4f, false, 0.2f, kDt)) n = i + 1;
  }
  EXPECT_GE(n, 399);
  EXPECT_LE(n, 401);
}

TEST(ThrustLossCheck, SaturatedHighAndDescendingForOneSecond) {
  ParamTable t(Vehicle::kCopter);
  ThrustLossCheck tl;
  tl.load_params(t);
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(tl.update(true, false, 0.95f, 0.05f, -1.0f, kDt));  // climbing
  int n = -1;
  for (int i = 0; i < 1000 && n < 0; ++i) {
    if (tl.update(true, false, 0.95f, 0.05f, 1.0f, kDt)) n = i + 1;
  }
  EXPECT_GE(n, 399);
  EXPECT_LE(n, 401);
}

}  // namespace
}  // namespace rvp::core
