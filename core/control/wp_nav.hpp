// WpNav: straight-leg waypoint target generator (after AC_WPNav's straight legs; own code).
// An intermediate target point moves from the leg origin to the destination at up to
// WPNAV_SPEED (horizontal; climb/descent limited by WPNAV_SPEED_UP/DN), accelerating at
// WPNAV_ACCEL, held back when the vehicle lags more than the leash, and slowing for the end of
// the leg to a corner speed that depends on the turn into the next leg (0 for a stop, full speed
// for a straight continuation). The leg is "reached" when the target is at the destination, and
// for a stop (corner speed 0) also the vehicle within WPNAV_RADIUS of it. A corner passed at speed
// is AC_WPNav's fast waypoint; a stop is its regular one (DEVIATION: Copter 4.0 makes every
// zero-delay waypoint followed by another fast, sharp turns included).
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/param_table.hpp"

namespace rvp::core {

class WpNav {
 public:
  void load_params(const ParamTable& params) noexcept;

  // Begin a leg. next_dir_ned: unit direction of the following leg (nullptr / zero = stop at the
  // destination). initial_speed_mps: speed the target starts with along the leg.
  void start_leg(const float origin_ned_m[3], const float dest_ned_m[3],
                 const float* next_dir_ned, float initial_speed_mps) noexcept;

  // Advance the target point. vehicle_pos: current estimate.
  void update(const float vehicle_pos_ned_m[3], float dt_s) noexcept;

  bool reached() const noexcept { return reached_; }
  const float* target_pos() const noexcept { return target_pos_; }
  const float* target_vel() const noexcept { return target_vel_; }
  const float* target_accel() const noexcept { return target_accel_; }
  const float* origin() const noexcept { return origin_; }
  const float* dest() const noexcept { return dest_; }
  float track_speed_mps() const noexcept { return speed_; }
  // Bearing of the leg (rad, from north), for WP_YAW_BEHAVIOR.
  float leg_bearing_rad() const noexcept { return bearing_; }
  float leg_length_m() const noexcept { return length_; }

 private:
  float origin_[3] = {0.0f, 0.0f, 0.0f};
  float dest_[3] = {0.0f, 0.0f, 0.0f};
  float unit_[3] = {0.0f, 0.0f, 0.0f};
  float target_pos_[3] = {0.0f, 0.0f, 0.0f};
  float target_vel_[3] = {0.0f, 0.0f, 0.0f};
  float target_accel_[3] = {0.0f, 0.0f, 0.0f};
  float length_ = 0.0f;
  float along_ = 0.0f;
  float speed_ = 0.0f;
  float corner_speed_ = 0.0f;
  float max_speed_ = 5.0f;
  float leg_max_speed_ = 5.0f;
  float accel_ = 1.0f;
  float radius_ = 2.0f;
  float leash_ = 13.0f;
  float bearing_ = 0.0f;
  float speed_up_ = 2.5f, speed_dn_ = 1.5f;
  bool reached_ = false;
};

}  // namespace rvp::core
