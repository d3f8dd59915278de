// WpNav: the target waits at a destination the vehicle has not reached, and carries its corner
// speed into the next leg when it has.
#include "core/control/wp_nav.hpp"

#include <gtest/gtest.h>

namespace rvp::core {
namespace {

constexpr float kDt = 0.0025f;

// A 20 m leg east that continues straight on (so its corner speed is the full WPNAV_SPEED), with
// the target already run to the end.
WpNav straight_through_leg_at_its_end(const float vehicle[3]) {
  WpNav nav;
  nav.load_params(ParamTable(Vehicle::kCopter));
  const float origin[3] = {0.0f, 0.0f, -10.0f};
  const float dest[3] = {0.0f, 20.0f, -10.0f};
  const float next_dir[3] = {0.0f, 1.0f, 0.0f};
  nav.start_leg(origin, dest, next_dir, 5.0f);
  for (int i = 0; i < 4000; ++i) nav.update(vehicle, kDt);  // 10 s: the target has arrived
  return nav;
}

// A vehicle that overshot the destination by more than WPNAV_RADIUS: the parked target must not
// keep pushing it on (a feed-forward at the corner speed balanced the position correction back
// 13 m past the waypoint, and the mission never went on).
TEST(WpNav, TargetParkedForAnOvershootingVehicleHasNoFeedForward) {
  const float vehicle[3] = {0.0f, 33.0f, -10.0f};
  const WpNav nav = straight_through_leg_at_its_end(vehicle);
  ASSERT_FALSE(nav.reached());
  EXPECT_FLOAT_EQ(nav.target_pos()[1], 20.0f);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(nav.target_vel()[i], 0.0f) << i;
    EXPECT_EQ(nav.target_accel()[i], 0.0f) << i;
  }
  EXPECT_EQ(nav.track_speed_mps(), 0.0f);
}

// The vehicle at the destination: reached, and the target keeps the corner speed for the next
// leg (a straight continuation does not stop).
TEST(WpNav, ReachedStraightThroughKeepsTheCornerSpeed) {
  const float vehicle[3] = {0.0f, 19.5f, -10.0f};
  const WpNav nav = straight_through_leg_at_its_end(vehicle);
  ASSERT_TRUE(nav.reached());
  EXPECT_FLOAT_EQ(nav.track_speed_mps(), ParamTable(Vehicle::kCopter).get(ParamId::WPNAV_SPEED) * 0.01f);
  EXPECT_GT(nav.target_vel()[1], 0.0f);
}

}  // namespace
}  // namespace rvp::core
