// CopterAutopilot: the reference ArduCopter-like autopilot for an X quad. One update() is one
// 400 Hz control tick: estimator -> mode/navigation -> position P -> velocity PID -> acceleration
// -> lean angles (ANGLE_MAX) -> angle P (accel-limited) -> rate PID+FF -> X mixer with
// saturation priorities -> 4 motor commands. Safety checks (crash check, land detector,
// thrust loss, GPS glitch flag) run every tick.
//
// Every discrete event goes to the EventSink (if set) synchronously: parameter sets, mode
// changes (commanded or automatic), mission uploads (one event per item), the active mission
// item, arm/disarm (commanded, crash check, land complete).
//
// Modes: AUTO (mission: takes off to TAKEOFF/first item's altitude, flies waypoints at
// WPNAV_SPEED / WPNAV_ACCEL with WPNAV_RADIUS acceptance, LOITER_TIME, LAND, RTL; at the end of a
// mission without LAND/RTL it holds the last position), LOITER (hold position), LAND (descend at
// WPNAV_SPEED_DN to LAND_ALT_LOW then LAND_SPEED, disarm on landing), RTL (climb to RTL_ALT, go
// home, land), GUIDED (hold a commanded position). STABILIZE/ALT_HOLD need a pilot: kUnsupported.
// Arming is allowed in any supported mode; in AUTO an armed, landed copter starts its mission at
// once (ArduPilot's "AUTO_OPTIONS: allow arming / takeoff without raising throttle").
//
// Memory: ~3 KB object, no heap. Complexity of update(): O(1), bounded. Not thread-safe: call
// every method from the control context (or before the loop starts).
#pragma once

#include <cstdint>

#include "core/control/attitude_control.hpp"
#include "core/control/copter_mode.hpp"
#include "core/control/crash_check.hpp"
#include "core/control/estimator.hpp"
#include "core/control/event.hpp"
#include "core/control/land_detector.hpp"
#include "core/control/low_pass.hpp"
#include "core/control/mission.hpp"
#include "core/control/nav_target.hpp"
#include "core/control/param_table.hpp"
#include "core/control/position_control.hpp"
#include "core/control/quad_mixer.hpp"
#include "core/control/safety_status.hpp"
#include "core/control/sensor_frame.hpp"
#include "core/control/thrust_loss_check.hpp"
#include "core/control/vehicle_state.hpp"
#include "core/control/wp_nav.hpp"
#include "hal/status.hpp"

namespace rvp::core {

class CopterAutopilot {
 public:
  static constexpr float kLoopRate_hz = 400.0f;

  CopterAutopilot() noexcept;  // owns a ParamTable at copter defaults, disarmed, LOITER

  void set_event_sink(EventSink* sink) noexcept { sink_ = sink; }

  // Range-checked parameter set; on success emits ParamSet{name, old, new} (also when the value
  // is unchanged, as a GCS PARAM_SET is still an event). Complexity O(params) name lookup.
  [[nodiscard]] Status set_param(const char* name, float value, uint64_t t_us) noexcept;
  const ParamTable& params() const noexcept { return params_; }

  // Replaces the mission; emits one MissionItem event per item. If flying AUTO, restarts the
  // mission from item 0. Complexity O(items).
  void load_mission(const Mission& mission, uint64_t t_us) noexcept;
  const Mission& mission() const noexcept { return mission_; }

  [[nodiscard]] Status set_mode(CopterMode mode, uint64_t t_us) noexcept;
  [[nodiscard]] Status arm(uint64_t t_us) noexcept;     // kOk (also if already armed)
  [[nodiscard]] Status disarm(uint64_t t_us) noexcept;
  // GUIDED target (NED, m). Emits a MissionCurrent event with seq 0xFFFF. Switch to GUIDED first.
  [[nodiscard]] Status set_guided_target(const float pos_ned_m[3], uint64_t t_us) noexcept;

  void set_estimator_sources(const EstimatorSources& s) noexcept { est_.set_sources(s); }

  // One control tick. Complexity O(1) / Allocates no / Callable from the control context.
  ActuatorCommand update(const SensorFrame& frame) noexcept;

  const VehicleState& estimate() const noexcept { return est_.state(); }
  const Estimator& estimator() const noexcept { return est_; }
  const NavTarget& target() const noexcept { return target_; }
  const AttitudeTarget& attitude_target() const noexcept { return att_target_; }
  CopterMode mode() const noexcept { return mode_; }
  bool armed() const noexcept { return armed_; }
  MissionProgress mission_progress() const noexcept;
  const SafetyStatus& safety() const noexcept { return safety_; }
  const MixerLimits& mixer_limits() const noexcept { return mixer_.limits(); }
  float hover_throttle() const noexcept { return hover_thr_; }

 private:
  enum class Stage : uint8_t { kIdle, kTakeoff, kLeg, kHold, kLandDescend, kRtlClimb, kRtlReturn, kDone };

  void emit(const Event& e) noexcept;
  void emit_mode(CopterMode old_mode, CopterMode new_mode, EventReason r, uint64_t t_us) noexcept;
  void emit_arm(bool armed, EventReason r, uint64_t t_us) noexcept;
  void emit_mission_current(uint16_t seq, uint64_t t_us) noexcept;
  void change_mode(CopterMode mode, EventReason r, uint64_t t_us) noexcept;
  void do_disarm(EventReason r, uint64_t t_us) noexcept;
  void reload_params() noexcept;

  void enter_mode(uint64_t t_us) noexcept;
  void start_mission_item(uint16_t index, uint64_t t_us) noexcept;
  void advance_mission(uint64_t t_us) noexcept;
  void run_navigation(float dt_s, uint64_t t_us) noexcept;
  void run_auto(float dt_s, uint64_t t_us) noexcept;
  void run_land(float dt_s) noexcept;
  void hold_at(const float pos_ned_m[3]) noexcept;
  void start_leg_to(const float dest_ned_m[3], const float* next_dir) noexcept;
  void next_leg_direction(uint16_t index, const float from_ned_m[3], float out_dir[3],
                          bool* has_next) const noexcept;
  void update_yaw_target(float dt_s) noexcept;
  ActuatorCommand run_controllers(float dt_s) noexcept;
  void run_safety(float dt_s, uint64_t t_us) noexcept;
  void learn_hover(float dt_s) noexcept;

  ParamTable params_;
  uint32_t params_revision_ = 0xFFFFFFFFu;
  EventSink* sink_ = nullptr;
  Estimator est_;
  AttitudeControl att_;
  PositionControl pos_;
  WpNav wpnav_;
  QuadMixer mixer_;
  CrashCheck crash_;
  LandDetector land_;
  ThrustLossCheck tloss_;
  LowPass accel_ef_lpf_[3];
  Mission mission_;
  NavTarget target_;
  AttitudeTarget att_target_;
  SafetyStatus safety_;
  CopterMode mode_ = CopterMode::kLoiter;
  Stage stage_ = Stage::kIdle;
  bool armed_ = false;
  bool landed_ = true;
  bool mission_complete_ = false;
  uint16_t mission_index_ = 0;
  float hold_timer_s_ = 0.0f;
  float stage_alt_m_ = 0.0f;      // takeoff / RTL target altitude (up)
  float hold_pos_[3] = {0.0f, 0.0f, 0.0f};
  float home_[3] = {0.0f, 0.0f, 0.0f};
  float guided_[3] = {0.0f, 0.0f, 0.0f};
  float yaw_target_rad_ = 0.0f;
  float hover_thr_ = 0.35f;
  float land_speed_mps_ = 0.5f;
  float z_target_rate_ = 0.0f;
  uint64_t last_t_us_ = 0;
  bool have_t_ = false;
  bool takeoff_then_item_ = false;   // implicit takeoff before mission item mission_index_
  bool takeoff_then_guided_ = false;
  float land_pos_[3] = {0.0f, 0.0f, 0.0f};
  float last_dest_[3] = {0.0f, 0.0f, 0.0f};
  bool have_last_dest_ = false;
};

}  // namespace rvp::core
