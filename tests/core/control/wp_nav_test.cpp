// WpNav: a corner passed at speed is reached by the target (a fast waypoint) and keeps its speed
// into the next leg; a stop waits for the vehicle.
#include "core/control/wp_nav.hpp"

#include <gtest/gtest.h>

namespace rvp::core {
namespace {

constexpr float kDt = 0.0025f;

// A 20 m leg east, then a leg in direction next_dir; the target run for 10 s with the vehicle
// held at `vehicle` (long enough for the target to arrive).
WpNav leg_run_to_its_end(const float next_dir[3], const float vehicle[3]) {
  WpNav nav;
  nav.load_params(ParamTable(Vehicle::kCopter));
  const float origin[3] = {0.0f, 0.0f, -10.0f};
  const float dest[3] = {0.0f, 20.0f, -10.0f};
  nav.start_leg(origin, dest, next_dir, 5.0f);
  for (int i = 0; i < 4000; ++i) nav.update(vehicle, kDt);
  return nav;
}

const float kStraightOn[3] = {0.0f, 1.0f, 0.0f};
const float kRightAngle[3] = {1.0f, 0.0f, 0.0f};

// The vehicle passes a straight-through waypoint 2.5 m abeam (outside WPNAV_RADIUS): the leg is
// reached by the target, at full speed. When it also had to wait for the vehicle, its feed-forward
// kept pushing the vehicle on past the waypoint, away from it.
TEST(WpNav, StraightThroughWaypointIsReachedByTheTargetAtSpeed) {
  const float abeam_and_past[3] = {2.5f, 24.0f, -10.0f};
  const WpNav nav = leg_run_to_its_end(kStraightOn, abeam_and_past);
  EXPECT_TRUE(nav.reached());
  EXPECT_FLOAT_EQ(nav.track_speed_mps(), ParamTable(Vehicle::kCopter).get(ParamId::WPNAV_SPEED) * 0.01f);
  EXPECT_GT(nav.target_vel()[1], 0.0f);
}

// A right-angle corner is a stop: the target waits at it, still, until the vehicle is within
// WPNAV_RADIUS.
TEST(WpNav, StopWaitsForTheVehicle) {
  const float behind[3] = {0.0f, 14.0f, -10.0f};
  const WpNav far = leg_run_to_its_end(kRightAngle, behind);
  EXPECT_FALSE(far.reached());
  EXPECT_FLOAT_EQ(far.target_pos()[1], 20.0f);
  EXPECT_EQ(far.target_vel()[1], 0.0f);

  const float close[3] = {0.5f, 19.5f, -10.0f};
  EXPECT_TRUE(leg_run_to_its_end(kRightAngle, close).reached());
}

// A right angle from a leg origin a few decimetres off the planned line leaves a corner speed of
// about 1e-5 m/s: still a stop, not a fast waypoint that would turn before the vehicle is there.
TEST(WpNav, NearRightAngleIsAStop) {
  WpNav nav;
  nav.load_params(ParamTable(Vehicle::kCopter));
  const float origin[3] = {0.0f, -0.3f, -10.0f};
  const float dest[3] = {160.0f, 0.0f, -10.0f};
  const float east[3] = {0.0f, 1.0f, 0.0f};
  nav.start_leg(origin, dest, east, 0.0f);
  const float behind[3] = {150.0f, 0.0f, -10.0f};
  for (int i = 0; i < 40000; ++i) nav.update(behind, kDt);  // 100 s: the target is at the corner
  EXPECT_FLOAT_EQ(nav.target_pos()[0], 160.0f);
  EXPECT_FALSE(nav.reached());
  EXPECT_EQ(nav.track_speed_mps(), 0.0f);
}

}  // namespace
}  // namespace rvp::core
