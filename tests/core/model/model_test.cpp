// Physical sanity of the on-board models: equilibria, signs of the control effects, steady
// states, and that the regressors sysid fits with are the ones the model evaluates.
#include <gtest/gtest.h>

#include "core/math/basic.hpp"
#include "core/model/quad_model.hpp"
#include "core/model/rover_model.hpp"

namespace rvp::core::model {
namespace {

QuadCoefficients quad_coefficients() {
  QuadCoefficients c;
  c.thrust_mps2 = 6.0f;  // 4 motors at u = 1 give 24 m/s² of specific thrust
  c.drag_xy_per_s = 0.25f;
  c.drag_z_per_s = 0.4f;
  c.roll_accel_radps2 = 120.0f;
  c.pitch_accel_radps2 = 110.0f;
  c.yaw_accel_radps2 = 8.0f;
  c.rate_damping_rp_per_s = 2.0f;
  c.rate_damping_y_per_s = 1.0f;
  return c;
}

ActuatorCommand all_motors(float u) { return {{u, u, u, u}}; }

TEST(QuadModel, HoverThrottleHoldsAltitude) {
  const QuadCoefficients c = quad_coefficients();
  const float hover = math::sqrt(kGravityMps2 / (4.0f * c.thrust_mps2));
  VehicleState s{};
  s.pos_ned_m[2] = -10.0f;
  for (int i = 0; i < 400; ++i) s = quad_step(c, s, all_motors(hover), 0.0025f);
  EXPECT_NEAR(s.pos_ned_m[2], -10.0f, 1e-3f);
  EXPECT_NEAR(s.vel_ned_mps[2], 0.0f, 1e-3f);
}

TEST(QuadModel, MotorsOffFallsAtGravityUntilDragBalances) {
  const QuadCoefficients c = quad_coefficients();
  VehicleState s{};
  const VehicleState d = quad_derivative(c, s, all_motors(0.0f));
  EXPECT_FLOAT_EQ(d.vel_ned_mps[2], kGravityMps2);
  for (int i = 0; i < 40000; ++i) s = quad_step(c, s, all_motors(0.0f), 0.0025f);
  EXPECT_NEAR(s.vel_ned_mps[2], kGravityMps2 / c.drag_z_per_s, 0.01f);
}

TEST(QuadModel, LeftMotorsHarderRollsRight) {
  const QuadCoefficients c = quad_coefficients();
  const ActuatorCommand u{{0.4f, 0.6f, 0.6f, 0.4f}};  // 2 BL and 3 FL faster
  EXPECT_GT(quad_derivative(c, VehicleState{}, u).rates_body_radps[0], 0.0f);
}

TEST(QuadModel, FrontMotorsHarderPitchesNoseUp) {
  const QuadCoefficients c = quad_coefficients();
  const ActuatorCommand u{{0.6f, 0.4f, 0.6f, 0.4f}};  // 1 FR and 3 FL faster
  EXPECT_GT(quad_derivative(c, VehicleState{}, u).rates_body_radps[1], 0.0f);
}

TEST(QuadModel, CcwMotorsHarderYawsClockwise) {
  const QuadCoefficients c = quad_coefficients();
  const ActuatorCommand u{{0.6f, 0.6f, 0.4f, 0.4f}};  // CCW props 1, 2 faster: body turns CW
  EXPECT_GT(quad_derivative(c, VehicleState{}, u).rates_body_radps[2], 0.0f);
}

TEST(QuadModel, NoseDownPitchAcceleratesNorth) {
  const QuadCoefficients c = quad_coefficients();
  VehicleState s{};
  s.euler_rad[1] = -0.2f;
  const VehicleState d = quad_derivative(c, s, all_motors(0.65f));
  EXPECT_GT(d.vel_ned_mps[0], 0.5f);
  EXPECT_NEAR(d.vel_ned_mps[1], 0.0f, 1e-6f);
}

TEST(QuadModel, RollRightAcceleratesEastWhenFacingNorth) {
  const QuadCoefficients c = quad_coefficients();
  VehicleState s{};
  s.euler_rad[0] = 0.2f;
  EXPECT_GT(quad_derivative(c, s, all_motors(0.65f)).vel_ned_mps[1], 0.5f);
  s.euler_rad[2] = math::kHalfPi;  // facing east, rolling right pushes south
  EXPECT_LT(quad_derivative(c, s, all_motors(0.65f)).vel_ned_mps[0], -0.5f);
}

TEST(QuadModel, DerivativeIsLinearInCoefficientsThroughRegressors) {
  // ṡ_vel − g·e_z must equal k_T·regressor − drag·v: the form sysid's least squares assumes.
  const QuadCoefficients c = quad_coefficients();
  VehicleState s{};
  s.euler_rad[0] = 0.3f;
  s.euler_rad[1] = -0.2f;
  s.euler_rad[2] = 2.0f;
  s.vel_ned_mps[0] = 3.0f;
  s.vel_ned_mps[2] = -1.0f;
  s.rates_body_radps[0] = 0.5f;
  const ActuatorCommand u{{0.5f, 0.45f, 0.55f, 0.6f}};
  const QuadRegressors r = quad_regressors(s, u);
  const VehicleState d = quad_derivative(c, s, u);
  EXPECT_FLOAT_EQ(d.vel_ned_mps[0], c.thrust_mps2 * r.thrust_ned[0] - c.drag_xy_per_s * 3.0f);
  EXPECT_FLOAT_EQ(d.rates_body_radps[0], c.roll_accel_radps2 * r.sum_roll - c.rate_damping_rp_per_s * 0.5f);
}

TEST(QuadModel, CoefficientArrayRoundTrips) {
  const QuadCoefficients c = quad_coefficients();
  const QuadCoefficients back = QuadCoefficients::from_array(c.to_array());
  EXPECT_EQ(back.to_array(), c.to_array());
}

TEST(QuadModel, NearVerticalPitchStaysFinite) {
  VehicleState s{};
  s.euler_rad[1] = math::kHalfPi;
  s.rates_body_radps[2] = 1.0f;
  const VehicleState d = quad_derivative(quad_coefficients(), s, all_motors(0.5f));
  for (float v : d.euler_rad) EXPECT_TRUE(math::is_finite(v));
}

RoverCoefficients rover_coefficients() {
  RoverCoefficients c;
  c.throttle_accel_mps2 = 3.0f;
  c.drag_per_s = 1.5f;
  c.lateral_damping_per_s = 8.0f;
  c.steer_yaw_accel_radps2 = 2.0f;
  c.yaw_damping_mps2 = 4.0f;
  c.understeer_damping_per_m = 0.5f;
  return c;
}

TEST(RoverModel, ThrottleReachesTerminalSpeedAlongHeading) {
  const RoverCoefficients c = rover_coefficients();
  VehicleState s{};
  s.euler_rad[2] = math::kHalfPi;  // facing east
  for (int i = 0; i < 1000; ++i) s = rover_step(c, s, ActuatorCommand{{0.5f, 0.0f, 0.0f, 0.0f}}, 0.02f);
  EXPECT_NEAR(s.vel_ned_mps[1], 0.5f * c.throttle_accel_mps2 / c.drag_per_s, 1e-3f);
  EXPECT_NEAR(s.vel_ned_mps[0], 0.0f, 1e-3f);
  EXPECT_GT(s.pos_ned_m[1], 10.0f);
}

TEST(RoverModel, RightSteeringTurnsClockwiseOnlyWhenMoving) {
  const RoverCoefficients c = rover_coefficients();
  VehicleState still{};
  EXPECT_FLOAT_EQ(rover_derivative(c, still, ActuatorCommand{{0.0f, 1.0f, 0.0f, 0.0f}}).rates_body_radps[2], 0.0f);
  VehicleState moving{};
  moving.vel_ned_mps[0] = 2.0f;
  EXPECT_GT(rover_derivative(c, moving, ActuatorCommand{{0.0f, 0.5f, 0.0f, 0.0f}}).rates_body_radps[2], 0.0f);
}

TEST(RoverModel, SteadyTurnKeepsSpeedInBodyFrame) {
  // In a steady turn the NED velocity rotates with the vehicle; the body-frame speed stays.
  const RoverCoefficients c = rover_coefficients();
  VehicleState s{};
  for (int i = 0; i < 3000; ++i) s = rover_step(c, s, ActuatorCommand{{0.5f, 0.3f, 0.0f, 0.0f}}, 0.01f);
  const RoverBodyVelocity b = rover_body_velocity(s);
  EXPECT_NEAR(b.forward_mps, 1.0f, 0.02f);
  EXPECT_NEAR(b.lateral_mps, 0.0f, 0.05f);
  const float v = b.forward_mps;  // steady turn of the yaw equation (rover_model.hpp)
  EXPECT_NEAR(s.rates_body_radps[2],
              c.steer_yaw_accel_radps2 * v * 0.3f / (c.yaw_damping_mps2 + c.understeer_damping_per_m * v * rover_speed_bar(v)),
              0.01f);
}

TEST(RoverModel, SoftSpeedFloorIsContinuousAndStopsTurningAtRest) {
  EXPECT_FLOAT_EQ(rover_speed_bar(0.0f), kRoverModelMinSpeed_mps);
  EXPECT_NEAR(rover_speed_bar(3.0f), 3.0f, 0.05f);
  EXPECT_FLOAT_EQ(rover_speed_bar(-1.2f), rover_speed_bar(1.2f));
  const RoverCoefficients c = rover_coefficients();
  // Steering moment per unit steering grows smoothly from 0 (no step at the floor).
  float prev = 0.0f;
  for (int i = 1; i <= 40; ++i) {
    const float v = 0.05f * static_cast<float>(i);
    const float a = rover_yaw_accel(c, v, 1.0f, 0.0f);
    EXPECT_GT(a, prev) << v;
    prev = a;
  }
}

// The fade (saturating tyres) lowers the damping at large curvature but never makes it excite:
// with no steering, ṙ opposes r at every yaw rate and speed, also far outside the fitted range,
// and the fade's share is continuous where its hold on κ² starts.
TEST(RoverModel, DampingFadeNeverTurnsDampingIntoExcitation) {
  RoverCoefficients c = rover_coefficients();
  c.damping_fade_m3ps2 = 0.8f * c.yaw_damping_mps2;  // strong fade: the hold acts from κ ≈ 0.65
  for (float v : {0.0f, 0.3f, 1.0f, 3.0f, -1.0f}) {
    for (int i = 1; i <= 200; ++i) {
      const float r = 0.05f * static_cast<float>(i);
      const float up = rover_yaw_accel(c, v, 0.0f, r);
      EXPECT_LT(up, 0.0f) << "v " << v << " r " << r;
      EXPECT_FLOAT_EQ(rover_yaw_accel(c, v, 0.0f, -r), -up);
    }
  }
  RoverCoefficients no_fade = rover_coefficients();
  const float v_bar = rover_speed_bar(1.0f);
  const float r_hold = v_bar * math::sqrt(c.yaw_damping_mps2 / (3.0f * c.damping_fade_m3ps2));
  const float fade_below = rover_yaw_accel(c, 1.0f, 0.0f, 0.999f * r_hold) - rover_yaw_accel(no_fade, 1.0f, 0.0f, 0.999f * r_hold);
  const float fade_above = rover_yaw_accel(c, 1.0f, 0.0f, 1.001f * r_hold) - rover_yaw_accel(no_fade, 1.0f, 0.0f, 1.001f * r_hold);
  EXPECT_GT(fade_below, 0.0f);
  EXPECT_NEAR(fade_above, fade_below, 0.01f * fade_below);
}

}  // namespace
}  // namespace rvp::core::model
