// WpNav implementation (see wp_nav.hpp).
#include "core/control/wp_nav.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {

namespace {
constexpr float kMinCornerSpeed_mps = 0.2f;
}  // namespace

void WpNav::load_params(const ParamTable& t) noexcept {
  max_speed_ = t.get(ParamId::WPNAV_SPEED) * 0.01f;
  accel_ = t.get(ParamId::WPNAV_ACCEL) * 0.01f;
  radius_ = t.get(ParamId::WPNAV_RADIUS) * 0.01f;
  speed_up_ = t.get(ParamId::WPNAV_SPEED_UP) * 0.01f;
  speed_dn_ = t.get(ParamId::WPNAV_SPEED_DN) * 0.01f;
  const float p = cm::fmax(t.get(ParamId::PSC_POSXY_P), 0.1f);
  // Leash as AC_WPNav sizes it: the distance the position controller can close without
  // exceeding the acceleration limit.
  leash_ = max_speed_ <= accel_ / p ? max_speed_ / p
                                     : accel_ / (2.0f * p * p) + max_speed_ * max_speed_ / (2.0f * accel_);
  leash_ = cm::fmax(leash_, 1.0f);
}

void WpNav::start_leg(const float origin[3], const float dest[3], const float* next_dir,
                      float initial_speed_mps) noexcept {
  float d[3];
  for (int i = 0; i < 3; ++i) {
    origin_[i] = origin[i];
    dest_[i] = dest[i];
    target_pos_[i] = origin[i];
    target_vel_[i] = target_accel_[i] = 0.0f;
    d[i] = dest[i] - origin[i];
  }
  length_ = cm::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (int i = 0; i < 3; ++i) unit_[i] = length_ > 1.0e-3f ? d[i] / length_ : 0.0f;
  bearing_ = cm::atan2(d[1], d[0]);
  along_ = 0.0f;
  reached_ = false;
  // Speed limit along the leg from the horizontal and vertical limits.
  const float h = cm::sqrt(unit_[0] * unit_[0] + unit_[1] * unit_[1]);
  float vmax = h > 1.0e-3f ? max_speed_ / h : 1.0e9f;
  if (unit_[2] < -1.0e-3f) vmax = cm::fmin(vmax, speed_up_ / -unit_[2]);
  if (unit_[2] > 1.0e-3f) vmax = cm::fmin(vmax, speed_dn_ / unit_[2]);
  leg_max_speed_ = vmax;
  speed_ = cm::constrain(initial_speed_mps, 0.0f, vmax);
  // Corner speed from the turn into the next leg: straight on keeps speed, >= 90 deg stops.
  corner_speed_ = 0.0f;
  if (next_dir != nullptr && h > 1.0e-3f) {
    const float c = (unit_[0] * next_dir[0] + unit_[1] * next_dir[1]) / h;
    if (c > 0.0f) corner_speed_ = cm::fmin(vmax, max_speed_ * c * c);
  }
  // A turn that leaves almost no speed is a stop: a right angle with a leg origin a few decimetres
  // off the planned line would otherwise keep 1e-5 m/s and count as a fast waypoint.
  if (corner_speed_ < kMinCornerSpeed_mps) corner_speed_ = 0.0f;
}

void WpNav::update(const float vehicle_pos[3], float dt_s) noexcept {
  float rel[3], to_dest[3];
  for (int i = 0; i < 3; ++i) {
    rel[i] = vehicle_pos[i] - origin_[i];
    to_dest[i] = vehicle_pos[i] - dest_[i];
  }
  const float vehicle_along = rel[0] * unit_[0] + rel[1] * unit_[1] + rel[2] * unit_[2];
  const float remaining = cm::fmax(length_ - along_, 0.0f);
  float v_des = cm::fmin(leg_max_speed_, cm::sqrt(corner_speed_ * corner_speed_ + 2.0f * accel_ * remaining));
  const float prev = speed_;
  if (along_ - vehicle_along > leash_) {
    speed_ = cm::fmax(0.0f, speed_ - accel_ * dt_s);  // vehicle lags: hold the target back
  } else if (v_des > speed_) {
    speed_ = cm::fmin(v_des, speed_ + accel_ * dt_s);
  } else {
    speed_ = v_des;
  }
  along_ += speed_ * dt_s;
  if (along_ >= length_) {
    along_ = length_;
    speed_ = cm::fmin(speed_, corner_speed_);
  }
  const float dv = (speed_ - prev) / dt_s;
  for (int i = 0; i < 3; ++i) {
    target_pos_[i] = origin_[i] + unit_[i] * along_;
    target_vel_[i] = unit_[i] * speed_;
    target_accel_[i] = unit_[i] * dv;
  }
  const float dist = cm::sqrt(to_dest[0] * to_dest[0] + to_dest[1] * to_dest[1] + to_dest[2] * to_dest[2]);
  // A corner the target passes at speed is a fast waypoint (Copter AUTO makes every zero-delay
  // waypoint followed by another one fast): reached when the target arrives, wherever the vehicle
  // is. Requiring the vehicle within WPNAV_RADIUS there as well would park a moving target: its
  // feed-forward then holds a vehicle that passed the waypoint off to one side away from it. A stop
  // (corner speed 0: a turn of 90 deg or more, or the last item) still waits for the vehicle.
  reached_ = along_ >= length_ && (corner_speed_ > 0.0f || dist <= radius_);
}

}  // namespace rvp::core
