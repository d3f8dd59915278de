#include "host_tools/fieldsim/quad_plant.hpp"

#include <gtest/gtest.h>

namespace rvp::fieldsim {
namespace {

const ObstacleMap kNoObstacles;
const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();

TEST(QuadPlant, RestsOnTheGroundWithMotorsOff) {
  QuadPlant p;
  p.reset_on_ground(0.3);
  for (int i = 0; i < 800; ++i) p.step(0.0025, {0, 0, 0, 0}, kZero, kZero, kNoObstacles);
  EXPECT_TRUE(p.state().on_ground);
  EXPECT_LT(p.state().vel_ned_mps.norm(), 1e-3);
  EXPECT_NEAR(p.state().specific_force_body_mps2.z(), -kGravityMps2, 0.05);  // IMU reads 1 g up
  EXPECT_FALSE(p.crash().crashed());
}

TEST(QuadPlant, HoverThrottleHoldsAltitudeAndFarFromItDoesNot) {
  const QuadPlantParams params;
  auto vertical_speed_after = [&](double cmd) {
    QuadPlant p(params);
    p.reset_in_air(Eigen::Vector3d(0, 0, -50), kZero, Eigen::Quaterniond::Identity(), cmd);
    for (int i = 0; i < 400; ++i) p.step(0.0025, {cmd, cmd, cmd, cmd}, kZero, kZero, kNoObstacles);
    return p.state().vel_ned_mps.z();
  };
  // Near the hover command the vehicle barely moves vertically in 1 s (battery sag makes it sink
  // slowly); well above it climbs, well below it sinks.
  EXPECT_LT(std::fabs(vertical_speed_after(params.hover_throttle)), 0.6);
  EXPECT_LT(vertical_speed_after(params.hover_throttle + 0.1), -2.0);
  EXPECT_GT(vertical_speed_after(params.hover_throttle - 0.1), 2.0);
}

TEST(QuadPlant, FreeFallAcceleratesAtOneG) {
  QuadPlant p;
  p.reset_in_air(Eigen::Vector3d(0, 0, -500), kZero, Eigen::Quaterniond::Identity(), 0.0);
  for (int i = 0; i < 200; ++i) p.step(0.0025, {0, 0, 0, 0}, kZero, kZero, kNoObstacles);  // 0.5 s
  EXPECT_NEAR(p.state().vel_ned_mps.z(), 0.5 * kGravityMps2, 0.1);
  // Almost weightless accelerometer: only body drag at ~5 m/s (well under 1 m/s^2) remains.
  EXPECT_LT(p.state().specific_force_body_mps2.norm(), 1.0);
}

TEST(QuadPlant, DragGivesATerminalVelocity) {
  QuadPlant p;
  p.reset_in_air(Eigen::Vector3d(0, 0, -5000), kZero, Eigen::Quaterniond::Identity(), 0.0);
  double v_prev = 0.0;
  for (int s = 0; s < 30; ++s) {
    v_prev = p.state().vel_ned_mps.z();
    for (int i = 0; i < 400; ++i) p.step(0.0025, {0, 0, 0, 0}, kZero, kZero, kNoObstacles);
  }
  const double v = p.state().vel_ned_mps.z();
  EXPECT_LT(v, 0.5 * kGravityMps2 * 30.0);  // far below the vacuum speed
  EXPECT_GT(v, 5.0);
  EXPECT_LT(std::fabs(v - v_prev), 0.05);   // settled
  // Drag balances weight: the accelerometer reads about 1 g again.
  EXPECT_NEAR(p.state().specific_force_body_mps2.norm(), kGravityMps2, 0.3);
}

TEST(QuadPlant, HardLandingIsACrash) {
  QuadPlant p;
  p.reset_in_air(Eigen::Vector3d(0, 0, -3), Eigen::Vector3d(0, 0, 6), Eigen::Quaterniond::Identity(), 0.0);
  for (int i = 0; i < 800 && !p.crash().crashed(); ++i) p.step(0.0025, {0, 0, 0, 0}, kZero, kZero, kNoObstacles);
  EXPECT_EQ(p.crash().kind, CrashKind::kImpact);
}

TEST(QuadPlant, ObstacleContactIsACrash) {
  ObstacleMap walls({ObstacleShape{ObstacleKind::kWall, 5.0, 0.0, 0.3, 10.0, 20.0, 0.0}});
  QuadPlant p;
  const double h = QuadPlantParams{}.hover_throttle;
  p.reset_in_air(Eigen::Vector3d(0, 0, -5), Eigen::Vector3d(3, 0, 0), Eigen::Quaterniond::Identity(), h);
  for (int i = 0; i < 1600 && !p.crash().crashed(); ++i) p.step(0.0025, {h, h, h, h}, kZero, kZero, walls);
  EXPECT_EQ(p.crash().kind, CrashKind::kObstacle);
  EXPECT_EQ(p.crash().obstacle, 0);
}

TEST(QuadPlant, WindPushesAHoveringVehicleDownwind) {
  QuadPlant p;
  const double h = QuadPlantParams{}.hover_throttle;
  p.reset_in_air(Eigen::Vector3d(0, 0, -50), kZero, Eigen::Quaterniond::Identity(), h);
  const Eigen::Vector3d wind(0.0, 8.0, 0.0);  // blowing towards the east
  for (int i = 0; i < 400; ++i) p.step(0.0025, {h, h, h, h}, wind, kZero, kNoObstacles);
  EXPECT_GT(p.state().vel_ned_mps.y(), 0.5);
}

}  // namespace
}  // namespace rvp::fieldsim
