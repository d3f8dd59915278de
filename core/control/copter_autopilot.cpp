// CopterAutopilot implementation: modes and mission sequencing here; the loops live in
// PositionControl / AttitudeControl / QuadMixer, the checks in their own classes.
#include "core/control/copter_autopilot.hpp"

#include "core/control/math_shim.hpp"
#include "core/control/sensor_calibration.hpp"

namespace rvp::core {
namespace {

constexpr float kNominalDt_s = 1.0f / CopterAutopilot::kLoopRate_hz;
constexpr uint16_t kGuidedSeq = 0xFFFFu;

bool is_leg_item(const MissionItem& it) noexcept {
  return it.cmd == MissionCmd::kWaypoint || it.cmd == MissionCmd::kLoiterTime;
}

void copy3(const float* in, float* out) noexcept {
  out[0] = in[0]; out[1] = in[1]; out[2] = in[2];
}

}  // namespace

CopterAutopilot::CopterAutopilot() noexcept : params_(Vehicle::kCopter) { reload_params(); }

// ---- events ------------------------------------------------------------------------------------
void CopterAutopilot::emit(const Event& e) noexcept {
  if (sink_ != nullptr) sink_->on_event(e);
}

void CopterAutopilot::emit_mode(CopterMode o, CopterMode n, EventReason r, uint64_t t_us) noexcept {
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kModeChange;
  e.mode_change = ModeChangeEvent{static_cast<uint8_t>(o), static_cast<uint8_t>(n), r};
  emit(e);
}

void CopterAutopilot::emit_arm(bool armed, EventReason r, uint64_t t_us) noexcept {
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kArm;
  e.arm = ArmEvent{armed, r};
  emit(e);
}

void CopterAutopilot::emit_mission_current(uint16_t seq, uint64_t t_us) noexcept {
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kMissionCurrent;
  e.mission = MissionItemEvent{};
  e.mission.seq = seq;
  if (seq < mission_.size()) {
    const MissionItem& it = mission_[seq];
    e.mission.cmd = static_cast<uint16_t>(it.cmd);
    e.mission.x_m = it.x_m;
    e.mission.y_m = it.y_m;
    e.mission.z_m = it.alt_m;
    e.mission.param = it.param;
  } else if (seq == kGuidedSeq) {
    e.mission.x_m = guided_[0];
    e.mission.y_m = guided_[1];
    e.mission.z_m = -guided_[2];
  }
  emit(e);
}

// ---- commands ----------------------------------------------------------------------------------
Status CopterAutopilot::set_param(const char* name, float value, uint64_t t_us) noexcept {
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

void CopterAutopilot::reload_params() noexcept {
  att_.load_params(params_);
  pos_.load_params(params_);
  wpnav_.load_params(params_);
  crash_.load_params(params_);
  land_.load_params(params_);
  tloss_.load_params(params_);
  MixerConfig mc;
  mc.spin_min = params_.get(ParamId::MOT_SPIN_MIN);
  mc.spin_max = params_.get(ParamId::MOT_SPIN_MAX);
  mc.thrust_expo = params_.get(ParamId::MOT_THST_EXPO);
  mc.yaw_headroom = params_.get(ParamId::MOT_YAW_HEADROOM) * 0.001f;
  mixer_.set_config(mc);
  if (params_.get(ParamId::MOT_HOVER_LEARN) < 0.5f || !armed_) {
    hover_thr_ = params_.get(ParamId::MOT_THST_HOVER);
  }
  land_speed_mps_ = params_.get(ParamId::LAND_SPEED) * 0.01f;
  EstimatorConfig ec = est_.config();
  ec.gps_delay_s = params_.get(ParamId::GPS_DELAY_MS) * 0.001f;
  ec.pos_gate_sigma = params_.get(ParamId::EK3_POS_I_GATE) * 0.01f;
  ec.vel_gate_sigma = params_.get(ParamId::EK3_VEL_I_GATE) * 0.01f;
  ec.hgt_gate_sigma = params_.get(ParamId::EK3_HGT_I_GATE) * 0.01f;
  ec.gps_vel_noise_mps = params_.get(ParamId::EK3_VELNE_M_NSE);
  load_sensor_calibration(params_, &ec);
  est_.set_config(ec);
  params_revision_ = params_.revision();
}

void CopterAutopilot::load_mission(const Mission& mission, uint64_t t_us) noexcept {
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
  if (mode_ == CopterMode::kAuto && armed_) enter_mode(t_us);
}

Status CopterAutopilot::set_mode(CopterMode mode, uint64_t t_us) noexcept {
  switch (mode) {
    case CopterMode::kAuto:
    case CopterMode::kGuided:
    case CopterMode::kLoiter:
    case CopterMode::kRtl:
    case CopterMode::kLand:
      break;
    case CopterMode::kStabilize:
    case CopterMode::kAltHold:
      return Status::kUnsupported;
  }
  if (mode == mode_) return Status::kOk;
  change_mode(mode, EventReason::kCommand, t_us);
  return Status::kOk;
}

void CopterAutopilot::change_mode(CopterMode mode, EventReason r, uint64_t t_us) noexcept {
  emit_mode(mode_, mode, r, t_us);
  mode_ = mode;
  enter_mode(t_us);
}

Status CopterAutopilot::arm(uint64_t t_us) noexcept {
  if (armed_) return Status::kOk;
  if (!est_.status().initialised) return Status::kUnsupported;  // pre-arm: estimator not ready
  const VehicleState& s = est_.state();
  est_.end_alignment();
  armed_ = true;
  landed_ = true;
  copy3(s.pos_ned_m, home_);
  crash_.reset();
  tloss_.reset();
  land_.reset(true);
  att_.reset(s);
  pos_.reset(0.0f);
  safety_.crash_detected = false;
  hover_thr_ = params_.get(ParamId::MOT_THST_HOVER);
  yaw_target_rad_ = s.euler_rad[2];
  emit_arm(true, EventReason::kCommand, t_us);
  enter_mode(t_us);
  return Status::kOk;
}

Status CopterAutopilot::disarm(uint64_t t_us) noexcept {
  if (armed_) do_disarm(EventReason::kCommand, t_us);
  return Status::kOk;
}

void CopterAutopilot::do_disarm(EventReason r, uint64_t t_us) noexcept {
  armed_ = false;
  landed_ = true;
  stage_ = Stage::kIdle;
  target_.valid = false;
  emit_arm(false, r, t_us);
}

Status CopterAutopilot::set_guided_target(const float pos_ned_m[3], uint64_t t_us) noexcept {
  if (mode_ != CopterMode::kGuided) return Status::kInvalidArgument;
  copy3(pos_ned_m, guided_);
  emit_mission_current(kGuidedSeq, t_us);
  if (!armed_) return Status::kOk;
  if (landed_) {
    if (-guided_[2] - (-est_.state().pos_ned_m[2]) < 0.5f) return Status::kOk;
    stage_alt_m_ = -guided_[2];
    takeoff_then_guided_ = true;
    takeoff_then_item_ = false;
    const VehicleState& s = est_.state();
    const float dest[3] = {s.pos_ned_m[0], s.pos_ned_m[1], guided_[2]};
    copy3(s.pos_ned_m, last_dest_);
    stage_ = Stage::kTakeoff;
    start_leg_to(dest, nullptr);
  } else {
    copy3(target_.pos_ned_m, last_dest_);
    stage_ = Stage::kLeg;
    start_leg_to(guided_, nullptr);
  }
  return Status::kOk;
}

// ---- mode entry and mission sequencing --------------------------------------------------------
void CopterAutopilot::hold_at(const float pos[3]) noexcept {
  copy3(pos, hold_pos_);
  stage_ = Stage::kHold;
}

void CopterAutopilot::start_leg_to(const float dest[3], const float* next_dir) noexcept {
  const float* origin = have_last_dest_ ? last_dest_ : est_.state().pos_ned_m;
  float o[3];
  copy3(origin, o);
  const float v0 = stage_ == Stage::kLeg ? wpnav_.track_speed_mps() : 0.0f;
  wpnav_.start_leg(o, dest, next_dir, v0);
  copy3(dest, last_dest_);
  have_last_dest_ = true;
}

void CopterAutopilot::enter_mode(uint64_t t_us) noexcept {
  const VehicleState& s = est_.state();
  have_last_dest_ = false;
  takeoff_then_item_ = takeoff_then_guided_ = false;
  if (!armed_) { stage_ = Stage::kIdle; return; }
  const float* here = landed_ ? s.pos_ned_m : (target_.valid ? target_.pos_ned_m : s.pos_ned_m);
  switch (mode_) {
    case CopterMode::kAuto:
      mission_complete_ = false;
      if (mission_.empty()) { hold_at(here); break; }
      start_mission_item(0, t_us);
      break;
    case CopterMode::kGuided:
      copy3(here, guided_);
      hold_at(here);
      break;
    case CopterMode::kLand:
      copy3(s.pos_ned_m, land_pos_);
      stage_ = Stage::kLandDescend;
      break;
    case CopterMode::kRtl:
      stage_alt_m_ = cm::fmax(params_.get(ParamId::RTL_ALT) * 0.01f - home_[2], -s.pos_ned_m[2]);
      stage_ = Stage::kRtlClimb;
      {
        const float dest[3] = {here[0], here[1], -stage_alt_m_};
        copy3(here, last_dest_);
        have_last_dest_ = true;
        start_leg_to(dest, nullptr);
      }
      break;
    case CopterMode::kLoiter:
    case CopterMode::kStabilize:
    case CopterMode::kAltHold:
      hold_at(here);
      break;
  }
  if (landed_ && (stage_ == Stage::kLandDescend || stage_ == Stage::kRtlClimb)) {
    do_disarm(EventReason::kLandComplete, t_us);  // already on the ground
  }
}

void CopterAutopilot::next_leg_direction(uint16_t index, const float from[3], float out_dir[3],
                                         bool* has_next) const noexcept {
  *has_next = false;
  if (index + 1u >= mission_.size()) return;
  const MissionItem& cur = mission_[index];
  const MissionItem& nxt = mission_[static_cast<uint16_t>(index + 1u)];
  if (cur.param > 0.0f || cur.cmd != MissionCmd::kWaypoint || !is_leg_item(nxt)) return;
  const float dx = nxt.x_m - from[0], dy = nxt.y_m - from[1];
  const float d = cm::sqrt(dx * dx + dy * dy);
  if (d < 0.1f) return;
  out_dir[0] = dx / d;
  out_dir[1] = dy / d;
  out_dir[2] = 0.0f;
  *has_next = true;
}

void CopterAutopilot::start_mission_item(uint16_t index, uint64_t t_us) noexcept {
  mission_index_ = index;
  if (index >= mission_.size()) {
    mission_complete_ = true;
    hold_at(have_last_dest_ ? last_dest_ : est_.state().pos_ned_m);
    return;
  }
  const MissionItem& it = mission_[index];
  const VehicleState& s = est_.state();
  emit_mission_current(index, t_us);
  hold_timer_s_ = 0.0f;
  if (landed_ && it.cmd != MissionCmd::kLand && it.cmd != MissionCmd::kRtl) {
    // Take off first (explicit TAKEOFF item, or implicitly to this item's altitude).
    stage_alt_m_ = cm::fmax(it.alt_m, 1.0f);
    takeoff_then_item_ = it.cmd != MissionCmd::kTakeoff;
    const float dest[3] = {s.pos_ned_m[0], s.pos_ned_m[1], -stage_alt_m_};
    copy3(s.pos_ned_m, last_dest_);
    have_last_dest_ = true;
    stage_ = Stage::kTakeoff;
    start_leg_to(dest, nullptr);
    return;
  }
  const float prev_alt = have_last_dest_ ? -last_dest_[2] : -s.pos_ned_m[2];
  switch (it.cmd) {
    case MissionCmd::kTakeoff: {
      const float cur[3] = {have_last_dest_ ? last_dest_[0] : s.pos_ned_m[0],
                            have_last_dest_ ? last_dest_[1] : s.pos_ned_m[1], -it.alt_m};
      stage_ = Stage::kLeg;
      start_leg_to(cur, nullptr);
      break;
    }
    case MissionCmd::kWaypoint:
    case MissionCmd::kLoiterTime: {
      const float alt = it.alt_m > 0.0f ? it.alt_m : prev_alt;
      float dest[3] = {it.x_m, it.y_m, -alt};
      if (it.here && it.cmd == MissionCmd::kLoiterTime) { dest[0] = s.pos_ned_m[0]; dest[1] = s.pos_ned_m[1]; }
      float dir[3];
      bool has_next = false;
      next_leg_direction(index, dest, dir, &has_next);
      const Stage prev = stage_;
      stage_ = prev == Stage::kLeg ? Stage::kLeg : Stage::kLeg;
      start_leg_to(dest, has_next ? dir : nullptr);
      break;
    }
    case MissionCmd::kLand:
      if (it.here) { land_pos_[0] = s.pos_ned_m[0]; land_pos_[1] = s.pos_ned_m[1]; }
      else { land_pos_[0] = it.x_m; land_pos_[1] = it.y_m; }
      if (!it.here) {
        const float dest[3] = {it.x_m, it.y_m, -prev_alt};
        stage_ = Stage::kRtlReturn;  // fly there first, then descend
        start_leg_to(dest, nullptr);
      } else {
        stage_ = Stage::kLandDescend;
      }
      break;
    case MissionCmd::kRtl: {
      stage_alt_m_ = cm::fmax(params_.get(ParamId::RTL_ALT) * 0.01f - home_[2], -s.pos_ned_m[2]);
      const float dest[3] = {s.pos_ned_m[0], s.pos_ned_m[1], -stage_alt_m_};
      stage_ = Stage::kRtlClimb;
      start_leg_to(dest, nullptr);
      break;
    }
  }
}

void CopterAutopilot::advance_mission(uint64_t t_us) noexcept {
  start_mission_item(static_cast<uint16_t>(mission_index_ + 1u), t_us);
}

MissionProgress CopterAutopilot::mission_progress() const noexcept {
  MissionProgress p;
  p.current_index = mission_index_;
  p.count = mission_.size();
  p.complete = mission_complete_;
  return p;
}

// ---- per-tick navigation ----------------------------------------------------------------------
void CopterAutopilot::run_land(float dt_s) noexcept {
  const VehicleState& s = est_.state();
  const float alt_above_home = -(s.pos_ned_m[2] - home_[2]);
  const float speed = alt_above_home > params_.get(ParamId::LAND_ALT_LOW) * 0.01f
                          ? params_.get(ParamId::WPNAV_SPEED_DN) * 0.01f
                          : land_speed_mps_;
  target_.pos_ned_m[0] = land_pos_[0];
  target_.pos_ned_m[1] = land_pos_[1];
  // Descend by velocity: the altitude target runs at `speed` but never more than 1 m ahead.
  float z = target_.pos_ned_m[2] + speed * dt_s;
  z = cm::constrain(z, s.pos_ned_m[2] - 1.0f, s.pos_ned_m[2] + 1.0f);
  target_.pos_ned_m[2] = z;
  for (int i = 0; i < 3; ++i) target_.vel_ned_mps[i] = 0.0f;
  target_.vel_ned_mps[2] = speed;
}

void CopterAutopilot::run_auto(float dt_s, uint64_t t_us) noexcept {
  const VehicleState& s = est_.state();
  switch (stage_) {
    case Stage::kTakeoff:
    case Stage::kLeg:
    case Stage::kRtlClimb:
    case Stage::kRtlReturn:
      wpnav_.update(s.pos_ned_m, dt_s);
      copy3(wpnav_.target_pos(), target_.pos_ned_m);
      copy3(wpnav_.target_vel(), target_.vel_ned_mps);
      if (!wpnav_.reached()) break;
      if (stage_ == Stage::kTakeoff) {
        stage_ = Stage::kHold;
        copy3(wpnav_.dest(), hold_pos_);
        if (takeoff_then_guided_) {
          takeoff_then_guided_ = false;
          stage_ = Stage::kLeg;
          start_leg_to(guided_, nullptr);
        } else if (mode_ == CopterMode::kAuto) {
          if (takeoff_then_item_) start_mission_item(mission_index_, t_us);
          else advance_mission(t_us);
          takeoff_then_item_ = false;
        }
      } else if (stage_ == Stage::kRtlClimb) {
        const float dest[3] = {home_[0], home_[1], -stage_alt_m_};
        stage_ = Stage::kRtlReturn;
        start_leg_to(dest, nullptr);
      } else if (stage_ == Stage::kRtlReturn) {
        if (mode_ == CopterMode::kRtl || mission_index_ >= mission_.size() ||
            mission_[mission_index_].cmd == MissionCmd::kRtl) {
          land_pos_[0] = home_[0];
          land_pos_[1] = home_[1];
        }
        stage_ = Stage::kLandDescend;
      } else if (mode_ == CopterMode::kAuto) {
        const MissionItem& it = mission_[mission_index_];
        if (it.param > 0.0f && (it.cmd == MissionCmd::kWaypoint || it.cmd == MissionCmd::kLoiterTime)) {
          hold_timer_s_ = 0.0f;
          copy3(wpnav_.dest(), hold_pos_);
          stage_ = Stage::kHold;
        } else {
          advance_mission(t_us);
        }
      } else {
        copy3(wpnav_.dest(), hold_pos_);
        stage_ = Stage::kHold;
      }
      break;
    case Stage::kHold:
      copy3(hold_pos_, target_.pos_ned_m);
      for (float& v : target_.vel_ned_mps) v = 0.0f;
      if (mode_ == CopterMode::kAuto && !mission_complete_ && mission_index_ < mission_.size()) {
        hold_timer_s_ += dt_s;
        if (hold_timer_s_ >= mission_[mission_index_].param) advance_mission(t_us);
      }
      break;
    case Stage::kLandDescend:
      run_land(dt_s);
      break;
    case Stage::kIdle:
    case Stage::kDone:
      copy3(s.pos_ned_m, target_.pos_ned_m);
      for (float& v : target_.vel_ned_mps) v = 0.0f;
      break;
  }
}

void CopterAutopilot::update_yaw_target(float /*dt_s*/) noexcept {
  const int behaviour = static_cast<int>(params_.get(ParamId::WP_YAW_BEHAVIOR) + 0.5f);
  const bool on_leg = stage_ == Stage::kLeg || stage_ == Stage::kRtlReturn;
  if (!on_leg || behaviour == 0) return;
  if (behaviour == 2 && mode_ == CopterMode::kRtl) return;
  const float* o = wpnav_.origin();
  const float* d = wpnav_.dest();
  const float dx = d[0] - o[0], dy = d[1] - o[1];
  if (dx * dx + dy * dy < 4.0f) return;
  if (behaviour == 3) {
    const float* v = est_.state().vel_ned_mps;
    if (v[0] * v[0] + v[1] * v[1] > 1.0f) yaw_target_rad_ = cm::atan2(v[1], v[0]);
    return;
  }
  yaw_target_rad_ = wpnav_.leg_bearing_rad();
}

// ---- controllers, safety, hover learning ----------------------------------------------------
ActuatorCommand CopterAutopilot::run_controllers(float dt_s) noexcept {
  const VehicleState& s = est_.state();
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  const float* accel_ff = (stage_ == Stage::kLeg || stage_ == Stage::kRtlReturn ||
                           stage_ == Stage::kTakeoff || stage_ == Stage::kRtlClimb)
                              ? wpnav_.target_accel()
                              : zero;
  const PositionOutput po = pos_.update(target_.pos_ned_m, target_.vel_ned_mps, accel_ff, est_,
                                        mixer_.limits(), hover_thr_, dt_s);
  att_.input_euler(po.roll_rad, po.pitch_rad, yaw_target_rad_, s, dt_s);
  const Torques t = att_.rate_controller(s, mixer_.limits(), dt_s);
  const ActuatorCommand cmd = mixer_.mix(t.roll, t.pitch, t.yaw, po.throttle);
  copy3(po.vel_target_ned_mps, target_.vel_ned_mps);
  copy3(po.accel_target_ned_mps2, target_.accel_ned_mps2);
  target_.yaw_rad = yaw_target_rad_;
  copy3(att_.target_euler_rad(), att_target_.euler_rad);
  copy3(att_.rate_target_body_radps(), att_target_.rates_body_radps);
  att_target_.throttle = po.throttle;
  return cmd;
}

void CopterAutopilot::learn_hover(float dt_s) noexcept {
  if (params_.get(ParamId::MOT_HOVER_LEARN) < 0.5f) return;
  const VehicleState& s = est_.state();
  if (cm::fabs(s.vel_ned_mps[2]) > 0.3f || safety_.accel_ef_filt_mps2 > 1.0f) return;
  const float thr = mixer_.throttle_out() * cm::fmax(est_.dcm()[2][2], 0.5f);
  hover_thr_ += (dt_s / (dt_s + 2.0f)) * (thr - hover_thr_);
  hover_thr_ = cm::constrain(hover_thr_, 0.125f, 0.6875f);
}

void CopterAutopilot::run_safety(float dt_s, uint64_t t_us) noexcept {
  const VehicleState& s = est_.state();
  safety_.att_error_rad = att_.thrust_error_angle_rad();
  safety_.motors_saturated = mixer_.limits().throttle_upper || mixer_.limits().roll_pitch;
  safety_.gps_glitch = est_.status().gps_glitch;
  if (!landed_ && stage_ != Stage::kIdle) {
    const bool landed = land_.update(s.vel_ned_mps[2], mixer_.throttle_out(), hover_thr_,
                                     mixer_.limits().throttle_lower, safety_.accel_ef_filt_mps2, dt_s);
    if (landed) {
      landed_ = true;
      if (stage_ == Stage::kLandDescend) {
        stage_ = Stage::kDone;
        if (mode_ == CopterMode::kAuto) mission_complete_ = true;
        do_disarm(EventReason::kLandComplete, t_us);
      }
    }
  }
  safety_.landed = landed_;
  safety_.land_timer_s = land_.timer_s();
  tloss_.update(armed_, landed_, mixer_.throttle_out(), safety_.att_error_rad, s.vel_ned_mps[2], dt_s);
  safety_.thrust_loss = tloss_.detected();
  safety_.thrust_loss_timer_s = tloss_.timer_s();
  if (crash_.update(armed_, landed_, true, safety_.att_error_rad, safety_.accel_ef_filt_mps2, dt_s)) {
    safety_.crash_detected = true;
    do_disarm(EventReason::kCrashCheck, t_us);
  }
  safety_.crash_timer_s = crash_.timer_s();
}

ActuatorCommand CopterAutopilot::update(const SensorFrame& frame) noexcept {
  float dt = kNominalDt_s;
  if (have_t_ && frame.t_us > last_t_us_) {
    dt = cm::constrain(static_cast<float>(frame.t_us - last_t_us_) * 1.0e-6f, 1.0e-4f, 0.05f);
  }
  last_t_us_ = frame.t_us;
  have_t_ = true;
  if (params_.revision() != params_revision_) reload_params();
  est_.update(frame, kNominalDt_s);
  const VehicleState& s = est_.state();
  const float* a = est_.accel_ned_mps2();
  float am2 = 0.0f;
  for (int i = 0; i < 3; ++i) am2 += cm::sq(accel_ef_lpf_[i].apply(a[i], 1.0f, dt));
  safety_.accel_ef_filt_mps2 = cm::sqrt(am2);

  const bool ground_idle = !armed_ || (landed_ && stage_ != Stage::kTakeoff);
  if (!armed_) {
    target_.valid = false;
    copy3(s.pos_ned_m, target_.pos_ned_m);
    att_.reset(s);
    safety_.landed = true;
    return mixer_.idle(0.0f);
  }
  run_auto(dt, frame.t_us);
  update_yaw_target(dt);
  copy3(wpnav_.origin(), target_.leg_origin_ned_m);
  copy3(wpnav_.dest(), target_.leg_dest_ned_m);
  ActuatorCommand cmd{};
  if (ground_idle) {
    target_.valid = false;
    att_.relax(s, dt);
    pos_.relax(dt);
    yaw_target_rad_ = s.euler_rad[2];
    cmd = mixer_.idle(params_.get(ParamId::MOT_SPIN_ARM));
  } else {
    if (landed_) {  // leaving the ground: start the vertical loop at hover thrust
      landed_ = false;
      land_.reset(false);
      pos_.reset(0.0f);
      att_.reset(s);
    }
    target_.valid = true;
    cmd = run_controllers(dt);
    learn_hover(dt);
  }
  run_safety(dt, frame.t_us);
  if (!armed_) return mixer_.idle(0.0f);
  return cmd;
}

}  // namespace rvp::core
