// RoverPlant: what its accelerometer reads. Parked in a strong wind, static friction holds the
// rover, so the specific force is gravity's reaction alone (the wind's drag must not read as an
// acceleration, which the estimator would take for tilt); driving, the drag does act.
#include <gtest/gtest.h>

#include <cmath>

#include "host_tools/fieldsim/obstacle_map.hpp"
#include "host_tools/fieldsim/rover_plant.hpp"

namespace rvp::fieldsim {
namespace {

TEST(RoverPlant, ParkedInStrongWindFeelsNoHorizontalSpecificForce) {
  RoverPlant rover;
  rover.reset(0.0);
  const ObstacleMap none;
  const Eigen::Vector3d wind(-14.0, -14.0, 0.0);  // 20 m/s
  for (int k = 0; k < 200; ++k) {
    rover.step(0.02, 0.0, 0.0, wind, Eigen::Vector3d::Zero(), none);
    if (k < 50) continue;  // coming to rest
    const Eigen::Vector3d sf = rover.state().specific_force_body_mps2;
    ASSERT_LT(std::hypot(sf.x(), sf.y()), 0.02) << "tick " << k;
    EXPECT_LT(rover.state().vel_ned_mps.norm(), 0.2);
  }
}

TEST(RoverPlant, DrivingIntoTheWindFeelsTheDrag) {
  RoverPlant calm, windy;
  calm.reset(0.0);
  windy.reset(0.0);
  const ObstacleMap none;
  for (int k = 0; k < 250; ++k) {  // 5 s at full throttle
    calm.step(0.02, 1.0, 0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), none);
    windy.step(0.02, 1.0, 0.0, Eigen::Vector3d(-10.0, 0.0, 0.0), Eigen::Vector3d::Zero(), none);
  }
  EXPECT_LT(windy.state().specific_force_body_mps2.x(), calm.state().specific_force_body_mps2.x());
}

}  // namespace
}  // namespace rvp::fieldsim
