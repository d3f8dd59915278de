// RoverAutopilot: the reference ArduRover-like autopilot for a car-like (Ackermann or skid)
// rover. One update() is one 50 Hz tick: estimator -> mode/navigation (L1 on straight legs,
// WP_SPEED, WP_RADIUS, slow-down before turns limited by TURN_MAX_G) -> speed loop (ATC_SPEED_*,
// CRUISE_SPEED/CRUISE_THROTTLE feed-forward, ATC_ACCEL_MAX) -> steering-rate loop
// (ATC_STR_RAT_*, desired yaw rate = lateral accel / speed) -> ActuatorCommand
// (motor[0] = throttle -1..1, motor[1] = steering -1..1, + = right).
// Safety: RoverCrashCheck (CRASH_ANGLE, blocked check) -> HOLD (+ disarm if FS_CRASH_CHECK = 2).
// Modes: AUTO (waypoints; mission end -> HOLD), HOLD (throttle 0, steering 0), RTL (drive home,
// then HOLD), GUIDED (drive to a commanded point, then stop). MANUAL: kUnsupported.
// Events as CopterAutopilot. The rover ignores mission altitudes; TAKEOFF items are skipped and
// LAND / LOITER_TIME are treated as "stop here" / "wait param seconds".
//
// Memory: ~3 KB object, no heap. Complexity of update(): O(1). Not thread-safe.
#pragma once

#include <cstdint>

#include "core/control/copter_mode.hpp"
#include "core/control/estimator.hpp"
#include "core/control/event.hpp"
#include "core/control/l1_nav.hpp"
#include "core/control/low_pass.hpp"
#include "core/control/mission.hpp"
#include "core/control/nav_target.hpp"
#include "core/control/param_table.hpp"
#include "core/control/pid.hpp"
#include "core/control/rover_crash_check.hpp"
#include "core/control/safety_status.hpp"
#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "hal/status.hpp"

namespace rvp::core {

class RoverAutopilot {
 public:
  static constexpr float kLoopRate_hz = 50.0f;

  RoverAutopilot() noexcept;  // owns a ParamTable at rover defaults, disarmed, HOLD

  void set_event_sink(EventSink* sink) noexcept { sink_ = sink; }
  [[nodiscard]] Status set_param(const char* name, float value, uint64_t t_us) noexcept;
  const ParamTable& params() const noexcept { return params_; }
  void load_mission(const Mission& mission, uint64_t t_us) noexcept;
  const Mission& mission() const noexcept { return mission_; }
  [[nodiscard]] Status set_mode(RoverMode mode, uint64_t t_us) noexcept;
  [[nodiscard]] Status arm(uint64_t t_us) noexcept;
  [[nodiscard]] Status disarm(uint64_t t_us) noexcept;
  [[nodiscard]] Status set_guided_target(const float pos_ned_m[3], uint64_t t_us) noexcept;
  void set_estimator_sources(const EstimatorSources& s) noexcept { est_.set_sources(s); }

  // One control tick. Complexity O(1) / Allocates no / Callable from the control context.
  ActuatorCommand update(const SensorFrame& frame) noexcept;

  const VehicleState& estimate() const noexcept { return est_.state(); }
  const Estimator& estimator() const noexcept { return est_; }
  const NavTarget& target() const noexcept { return target_; }
  const AttitudeTarget& attitude_target() const noexcept { return att_target_; }
  RoverMode mode() const noexcept { return mode_; }
  bool armed() const noexcept { return armed_; }
  MissionProgress mission_progress() const noexcept;
  const SafetyStatus& safety() const noexcept { return safety_; }
  float crosstrack_m() const noexcept { return l1_.crosstrack_m(); }

 private:
  void emit(const Event& e) noexcept;
  void emit_mode(RoverMode old_mode, RoverMode new_mode, EventReason r, uint64_t t_us) noexcept;
  void emit_arm(bool armed, EventReason r, uint64_t t_us) noexcept;
  void emit_mission_current(uint16_t seq, uint64_t t_us) noexcept;
  void change_mode(RoverMode mode, EventReason r, uint64_t t_us) noexcept;
  void do_disarm(EventReason r, uint64_t t_us) noexcept;
  void reload_params() noexcept;
  void start_mission_item(uint16_t index, uint64_t t_us) noexcept;
  void start_leg(const float dest_ne_m[2]) noexcept;
  void run_auto(float dt_s, uint64_t t_us) noexcept;
  void drive_leg(float dt_s, float* speed_target, float* rate_target) noexcept;
  float corner_speed(uint16_t next_index) const noexcept;
  ActuatorCommand run_controllers(float speed_target_mps, float yaw_rate_target_radps,
                                  float dt_s) noexcept;

  ParamTable params_;
  uint32_t params_revision_ = 0xFFFFFFFFu;
  EventSink* sink_ = nullptr;
  Estimator est_;
  L1Nav l1_;
  Pid speed_pid_;
  Pid steer_pid_;
  RoverCrashCheck crash_;
  LowPass speed_lpf_;
  Mission mission_;
  NavTarget target_;
  AttitudeTarget att_target_;
  SafetyStatus safety_;
  RoverMode mode_ = RoverMode::kHold;
  bool armed_ = false;
  bool mission_complete_ = false;
  bool driving_ = false;     // a leg is active
  bool waiting_ = false;     // LOITER_TIME / WAYPOINT hold
  uint16_t mission_index_ = 0;
  float wait_timer_s_ = 0.0f;
  float leg_origin_[2] = {0.0f, 0.0f};
  float leg_dest_[2] = {0.0f, 0.0f};
  float leg_corner_speed_ = 0.0f;
  float speed_cmd_mps_ = 0.0f;   // accel-limited speed demand
  float throttle_out_ = 0.0f;
  float steer_out_ = 0.0f;
  float home_[3] = {0.0f, 0.0f, 0.0f};
  uint64_t last_t_us_ = 0;
  bool have_t_ = false;
};

}  // namespace rvp::core
