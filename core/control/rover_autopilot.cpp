// RoverAutopilot implementation: modes, mission sequencing, speed and steering-rate loops.
#include "core/control/rover_autopilot.hpp"

#include "core/control/math_shim.hpp"
#include "core/control/sensor_calibration.hpp"

namespace rvp::core {
namespace {

constexpr float kNominalDt_s = 1.0f / RoverAutopilot::kLoopRate_hz;
constexpr uint16_t kGuidedSeq = 0xFFFFu;
constexpr float kMinTurnSpeed_mps = 0.5f;

}  // namespace

RoverAutopilot::RoverAutopilot() noexcept : params_(Vehicle::kRover) { reload_params(); }

void RoverAutopilot::emit(const Event& e) noexcept {
  if (sink_ != nullptr) sink_->on_event(e);
}

void RoverAutopilot::emit_mode(RoverMode o, RoverMode n, EventReason r, uint64_t t_us) noexcept {
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kModeChange;
  e.mode_change = ModeChangeEvent{static_cast<uint8_t>(o), static_cast<uint8_t>(n), r};
  emit(e);
}

void RoverAutopilot::emit_arm(bool armed, EventReason r, uint64_t t_us) noexcept {
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kArm;
  e.arm = ArmEvent{armed, r};
  emit(e);
}

void RoverAutopilot::emit_mission_current(uint16_t seq, uint64_t t_us) noexcept {
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kMissionCurrent;
  e.mission = MissionItemEvent{};
  e.mission.seq = seq;
  if (seq < mission_.size()) {
    e.mission.cmd = static_cast<uint16_t>(mission_[seq].cmd);
    e.mission.x_m = mission_[seq].x_m;
    e.mission.y_m = mission_[seq].y_m;
    e.mission.param = mission_[seq].param;
  } else {
    e.mission.x_m = leg_dest_[0];
    e.mission.y_m = leg_dest_[1];
  }
  emit(e);
}

Status RoverAutopilot::set_param(const char* name, float value, uint64_t t_us) noexcept {
  ParamId id{};
  const Status found = params_.find(name, &id);
  if (!ok(found)) return found;
  const float old_value = params_.get(id);
  const Status s = params_.set(id, value);
  if (!ok(s)) return s;
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kParamSet;
  const char* src = ParamTable::info(id).name;
  std::size_t i = 0;
  for (; i < kParamNameMax && src[i] != '\0'; ++i) e.param_set.name[i] = src[i];
  for (; i <= kParamNameMax; ++i) e.param_set.name[i] = '\0';
  e.param_set.old_value = old_value;
  e.param_set.new_value = value;
  emit(e);
  reload_params();
  return Status::kOk;
}

void RoverAutopilot::reload_params() noexcept {
  using P = ParamId;
  PidGains sp;
  sp.p = params_.get(P::ATC_SPEED_P);
  sp.i = params_.get(P::ATC_SPEED_I);
  sp.d = params_.get(P::ATC_SPEED_D);
  sp.imax = params_.get(P::ATC_SPEED_IMAX);
  sp.filt_e_hz = params_.get(P::ATC_SPEED_FILT);
  sp.filt_d_hz = params_.get(P::ATC_SPEED_FILT);
  speed_pid_.set_gains(sp);
  PidGains st;
  st.p = params_.get(P::ATC_STR_RAT_P);
  st.i = params_.get(P::ATC_STR_RAT_I);
  st.d = params_.get(P::ATC_STR_RAT_D);
  st.ff = params_.get(P::ATC_STR_RAT_FF);
  st.imax = params_.get(P::ATC_STR_RAT_IMAX);
  st.filt_e_hz = params_.get(P::ATC_STR_RAT_FILT);
  st.filt_d_hz = params_.get(P::ATC_STR_RAT_FILT);
  steer_pid_.set_gains(st);
  l1_.load_params(params_);
  crash_.load_params(params_);
  EstimatorConfig ec = est_.config();
  ec.gps_delay_s = params_.get(P::GPS_DELAY_MS) * 0.001f;
  ec.pos_gate_sigma = params_.get(P::EK3_POS_I_GATE) * 0.01f;
  ec.vel_gate_sigma = params_.get(P::EK3_VEL_I_GATE) * 0.01f;
  ec.hgt_gate_sigma = params_.get(P::EK3_HGT_I_GATE) * 0.01f;
  ec.gps_vel_noise_mps = params_.get(P::EK3_VELNE_M_NSE);
  load_sensor_calibration(params_, &ec);
  est_.set_config(ec);
  params_revision_ = params_.revision();
}

void RoverAutopilot::load_mission(const Mission& mission, uint64_t t_us) noexcept {
  mission_ = mission;
  for (uint16_t i = 0; i < mission_.size(); ++i) {
    const MissionItem& it = mission_[i];
    Event e{};
    e.t_us = t_us;
    e.kind = EventKind::kMissionItem;
    e.mission = MissionItemEvent{i, mission_.size(), static_cast<uint16_t>(it.cmd), it.x_m, it.y_m,
                                 it.alt_m, it.param};
    emit(e);
  }
  mission_complete_ = false;
  mission_index_ = 0;
  if (mode_ == RoverMode::kAuto && armed_) start_mission_item(0, t_us);
}

Status RoverAutopilot::set_mode(RoverMode mode, uint64_t t_us) noexcept {
  switch (mode) {
    case RoverMode::kHold:
    case RoverMode::kAuto:
    case RoverMode::kRtl:
    case RoverMode::kGuided:
      break;
    case RoverMode::kManual:
      return Status::kUnsupported;
  }
  if (mode == mode_) return Status::kOk;
  change_mode(mode, EventReason::kCommand, t_us);
  return Status::kOk;
}

void RoverAutopilot::change_mode(RoverMode mode, EventReason r, uint64_t t_us) noexcept {
  emit_mode(mode_, mode, r, t_us);
  mode_ = mode;
  driving_ = waiting_ = false;
  const VehicleState& s = est_.state();
  switch (mode_) {
    case RoverMode::kAuto:
      mission_complete_ = false;
      if (armed_) start_mission_item(0, t_us);
      break;
    case RoverMode::kRtl: {
      leg_origin_[0] = s.pos_ned_m[0];
      leg_origin_[1] = s.pos_ned_m[1];
      start_leg(home_);
      break;
    }
    case RoverMode::kGuided:
    case RoverMode::kHold:
    case RoverMode::kManual:
      break;
  }
}

Status RoverAutopilot::arm(uint64_t t_us) noexcept {
  if (armed_) return Status::kOk;
  if (!est_.status().initialised) return Status::kUnsupported;
  est_.end_alignment();
  armed_ = true;
  for (int i = 0; i < 3; ++i) home_[i] = est_.state().pos_ned_m[i];
  crash_.reset();
  speed_pid_.reset();
  steer_pid_.reset();
  speed_cmd_mps_ = 0.0f;
  safety_.crash_detected = false;
  emit_arm(true, EventReason::kCommand, t_us);
  if (mode_ == RoverMode::kAuto) start_mission_item(0, t_us);
  return Status::kOk;
}

Status RoverAutopilot::disarm(uint64_t t_us) noexcept {
  if (armed_) do_disarm(EventReason::kCommand, t_us);
  return Status::kOk;
}

void RoverAutopilot::do_disarm(EventReason r, uint64_t t_us) noexcept {
  armed_ = false;
  driving_ = waiting_ = false;
  throttle_out_ = steer_out_ = 0.0f;
  emit_arm(false, r, t_us);
}

Status RoverAutopilot::set_guided_target(const float pos_ned_m[3], uint64_t t_us) noexcept {
  if (mode_ != RoverMode::kGuided) return Status::kInvalidArgument;
  const VehicleState& s = est_.state();
  leg_origin_[0] = s.pos_ned_m[0];
  leg_origin_[1] = s.pos_ned_m[1];
  start_leg(pos_ned_m);
  emit_mission_current(kGuidedSeq, t_us);
  return Status::kOk;
}

void RoverAutopilot::start_leg(const float dest_ne_m[2]) noexcept {
  leg_dest_[0] = dest_ne_m[0];
  leg_dest_[1] = dest_ne_m[1];
  leg_corner_speed_ = 0.0f;
  driving_ = true;
  waiting_ = false;
}

float RoverAutopilot::corner_speed(uint16_t next_index) const noexcept {
  if (next_index >= mission_.size()) return 0.0f;
  const MissionItem& n = mission_[next_index];
  if (n.cmd != MissionCmd::kWaypoint && n.cmd != MissionCmd::kLoiterTime) return 0.0f;
  const float a[2] = {leg_dest_[0] - leg_origin_[0], leg_dest_[1] - leg_origin_[1]};
  const float b[2] = {n.x_m - leg_dest_[0], n.y_m - leg_dest_[1]};
  const float la = cm::sqrt(a[0] * a[0] + a[1] * a[1]), lb = cm::sqrt(b[0] * b[0] + b[1] * b[1]);
  if (la < 0.1f || lb < 0.1f) return 0.0f;
  const float c = (a[0] * b[0] + a[1] * b[1]) / (la * lb);
  float wp_speed = params_.get(ParamId::WP_SPEED);
  if (wp_speed <= 0.0f) wp_speed = params_.get(ParamId::CRUISE_SPEED);
  return cm::fmax(kMinTurnSpeed_mps, wp_speed * cm::fmax(c, 0.0f));
}

void RoverAutopilot::start_mission_item(uint16_t index, uint64_t t_us) noexcept {
  // Skip items that mean nothing to a rover (TAKEOFF).
  while (index < mission_.size() && mission_[index].cmd == MissionCmd::kTakeoff) ++index;
  mission_index_ = index;
  const VehicleState& s = est_.state();
  if (index >= mission_.size()) {
    mission_complete_ = true;
    driving_ = waiting_ = false;
    if (mode_ != RoverMode::kHold) change_mode(RoverMode::kHold, EventReason::kMissionComplete, t_us);
    return;
  }
  emit_mission_current(index, t_us);
  const MissionItem& it = mission_[index];
  if (driving_) {
    leg_origin_[0] = leg_dest_[0];
    leg_origin_[1] = leg_dest_[1];
  } else {
    leg_origin_[0] = s.pos_ned_m[0];
    leg_origin_[1] = s.pos_ned_m[1];
  }
  switch (it.cmd) {
    case MissionCmd::kWaypoint:
    case MissionCmd::kLoiterTime: {
      const float dest[2] = {it.here ? s.pos_ned_m[0] : it.x_m, it.here ? s.pos_ned_m[1] : it.y_m};
      start_leg(dest);
      if (it.param <= 0.0f) leg_corner_speed_ = corner_speed(static_cast<uint16_t>(index + 1u));
      break;
    }
    case MissionCmd::kLand: {
      const float dest[2] = {it.here ? s.pos_ned_m[0] : it.x_m, it.here ? s.pos_ned_m[1] : it.y_m};
      start_leg(dest);
      break;
    }
    case MissionCmd::kRtl:
      start_leg(home_);
      break;
    case MissionCmd::kTakeoff:
      break;
  }
}

MissionProgress RoverAutopilot::mission_progress() const noexcept {
  MissionProgress p;
  p.current_index = mission_index_;
  p.count = mission_.size();
  p.complete = mission_complete_;
  return p;
}

void RoverAutopilot::drive_leg(float /*dt_s*/, float* speed_target, float* rate_target) noexcept {
  const VehicleState& s = est_.state();
  const float speed = cm::sqrt(s.vel_ned_mps[0] * s.vel_ned_mps[0] + s.vel_ned_mps[1] * s.vel_ned_mps[1]);
  const float lat_acc = l1_.update(leg_origin_, leg_dest_, s.pos_ned_m, s.euler_rad[2], speed);
  float wp_speed = params_.get(ParamId::WP_SPEED);
  if (wp_speed <= 0.0f) wp_speed = params_.get(ParamId::CRUISE_SPEED);
  const float decel = cm::fmax(params_.get(ParamId::ATC_ACCEL_MAX), 0.5f);
  const float v_stop = cm::sqrt(leg_corner_speed_ * leg_corner_speed_ + 2.0f * 0.5f * decel * l1_.dist_to_dest_m());
  *speed_target = cm::fmin(wp_speed, v_stop);
  const float max_lat = params_.get(ParamId::TURN_MAX_G) * cm::kGravity_mps2;
  const float lat = cm::constrain(lat_acc, -max_lat, max_lat);
  *rate_target = lat / cm::fmax(speed, kMinTurnSpeed_mps);
  // Heading far off the leg at low speed (start, after a stop): turn towards the aim directly.
  if (speed < kMinTurnSpeed_mps) {
    const float brg = cm::atan2(leg_dest_[1] - s.pos_ned_m[1], leg_dest_[0] - s.pos_ned_m[0]);
    *rate_target = cm::constrain(cm::wrap_pi(brg - s.euler_rad[2]), -1.0f, 1.0f);
  }
}

void RoverAutopilot::run_auto(float dt_s, uint64_t t_us) noexcept {
  float speed_t = 0.0f, rate_t = 0.0f;
  if (waiting_) {
    wait_timer_s_ += dt_s;
    if (mission_index_ < mission_.size() && wait_timer_s_ >= mission_[mission_index_].param) {
      waiting_ = false;
      start_mission_item(static_cast<uint16_t>(mission_index_ + 1u), t_us);
    }
  } else if (driving_) {
    drive_leg(dt_s, &speed_t, &rate_t);
    const float radius = params_.get(ParamId::WP_RADIUS);
    const bool reached = l1_.dist_to_dest_m() <= radius || l1_.along_track_m() >= l1_.leg_length_m();
    if (reached) {
      if (mode_ == RoverMode::kAuto && mission_index_ < mission_.size()) {
        const MissionItem& it = mission_[mission_index_];
        if (it.param > 0.0f && it.cmd != MissionCmd::kLand) {
          driving_ = false;
          waiting_ = true;
          wait_timer_s_ = 0.0f;
        } else {
          start_mission_item(static_cast<uint16_t>(mission_index_ + 1u), t_us);
        }
      } else if (mode_ == RoverMode::kRtl) {
        driving_ = false;
        change_mode(RoverMode::kHold, EventReason::kMissionComplete, t_us);
      } else {
        driving_ = false;
      }
    }
  }
  att_target_.speed_mps = speed_t;
  att_target_.rates_body_radps[2] = rate_t;
}

ActuatorCommand RoverAutopilot::run_controllers(float speed_t, float rate_t, float dt_s) noexcept {
  const VehicleState& s = est_.state();
  float sy, cy;
  cm::sincos(s.euler_rad[2], &sy, &cy);
  const float fwd_speed = s.vel_ned_mps[0] * cy + s.vel_ned_mps[1] * sy;
  const float accel = cm::fmax(params_.get(ParamId::ATC_ACCEL_MAX), 0.1f);
  speed_cmd_mps_ = cm::constrain(speed_t, speed_cmd_mps_ - accel * dt_s, speed_cmd_mps_ + accel * dt_s);
  const float cruise_thr = params_.get(ParamId::CRUISE_THROTTLE) * 0.01f;
  const float ff = speed_cmd_mps_ / params_.get(ParamId::CRUISE_SPEED) * cruise_thr;
  const bool thr_hi = throttle_out_ >= 1.0f, thr_lo = throttle_out_ <= -1.0f;
  throttle_out_ = cm::constrain(ff + speed_pid_.update(speed_cmd_mps_, fwd_speed, dt_s, thr_hi, thr_lo),
                                -1.0f, 1.0f);
  if (speed_cmd_mps_ <= 0.0f && fwd_speed < 0.05f) throttle_out_ = 0.0f;  // stopped: no creep
  const float rate_max = params_.get(ParamId::ATC_STR_RAT_MAX) * cm::kDegToRad;
  const float rt = rate_max > 0.0f ? cm::constrain(rate_t, -rate_max, rate_max) : rate_t;
  const bool st_hi = steer_out_ >= 1.0f, st_lo = steer_out_ <= -1.0f;
  steer_out_ = cm::constrain(steer_pid_.update(rt, s.rates_body_radps[2], dt_s, st_hi, st_lo), -1.0f, 1.0f);
  att_target_.rates_body_radps[2] = rt;
  att_target_.throttle = throttle_out_;
  ActuatorCommand cmd{};
  cmd.motor[0] = throttle_out_;
  cmd.motor[1] = steer_out_;
  return cmd;
}

ActuatorCommand RoverAutopilot::update(const SensorFrame& frame) noexcept {
  float dt = kNominalDt_s;
  if (have_t_ && frame.t_us > last_t_us_) {
    dt = cm::constrain(static_cast<float>(frame.t_us - last_t_us_) * 1.0e-6f, 1.0e-3f, 0.2f);
  }
  last_t_us_ = frame.t_us;
  have_t_ = true;
  if (params_.revision() != params_revision_) reload_params();
  est_.update(frame, kNominalDt_s);
  const VehicleState& s = est_.state();
  const float speed = cm::sqrt(s.vel_ned_mps[0] * s.vel_ned_mps[0] + s.vel_ned_mps[1] * s.vel_ned_mps[1]);
  safety_.landed = speed < 0.1f;
  safety_.gps_glitch = est_.status().gps_glitch;
  ActuatorCommand cmd{};
  if (!armed_) {
    target_.valid = false;
    throttle_out_ = steer_out_ = 0.0f;
    speed_cmd_mps_ = 0.0f;
    return cmd;
  }
  att_target_.speed_mps = 0.0f;
  att_target_.rates_body_radps[2] = 0.0f;
  if (mode_ == RoverMode::kAuto || mode_ == RoverMode::kRtl || mode_ == RoverMode::kGuided) {
    run_auto(dt, frame.t_us);
  }
  if (mode_ == RoverMode::kHold || !armed_) {
    speed_pid_.reset();
    steer_pid_.reset();
    speed_cmd_mps_ = 0.0f;
    throttle_out_ = steer_out_ = 0.0f;
  } else {
    cmd = run_controllers(att_target_.speed_mps, att_target_.rates_body_radps[2], dt);
  }
  target_.valid = driving_;
  target_.leg_origin_ned_m[0] = leg_origin_[0];
  target_.leg_origin_ned_m[1] = leg_origin_[1];
  target_.leg_dest_ned_m[0] = leg_dest_[0];
  target_.leg_dest_ned_m[1] = leg_dest_[1];
  target_.pos_ned_m[0] = leg_dest_[0];
  target_.pos_ned_m[1] = leg_dest_[1];
  const bool active = mode_ == RoverMode::kAuto || mode_ == RoverMode::kRtl || mode_ == RoverMode::kGuided;
  // DEVIATION(ArduRover uses the raw EKF ground speed): 1 Hz low-pass, so that GPS velocity
  // noise of a few cm/s around the 0.08 m/s threshold does not keep resetting the blocked timer.
  const float speed_filt = speed_lpf_.apply(speed, 1.0f, dt);
  if (crash_.update(armed_, active, s.euler_rad[0], s.euler_rad[1], speed_filt, s.rates_body_radps[2],
                    throttle_out_, dt)) {
    safety_.crash_detected = true;
    change_mode(RoverMode::kHold, EventReason::kCrashCheck, frame.t_us);
    if (crash_.action() >= 2) do_disarm(EventReason::kCrashCheck, frame.t_us);
    cmd = ActuatorCommand{};
  }
  safety_.crash_timer_s = crash_.timer_s();
  return cmd;
}

}  // namespace rvp::core
