// PositionControl: copter horizontal and vertical position controllers (after AC_PosControl;
// own code). Horizontal: position error -> square-root controller (PSC_POSXY_P, WPNAV_ACCEL) ->
// velocity target (+ feed-forward) -> velocity PID (PSC_VELXY_P/I/D, IMAX, FILT, D_FILT) ->
// acceleration target (+ feed-forward) -> lean angles (heading frame), limited to ANGLE_MAX and
// to the altitude-hold lean limit acos(throttle / 0.8) of the throttle filtered with
// ATC_ANG_LIM_TC (as AC_AttitudeControl_Multi: when holding altitude needs most of the thrust, the
// lean that would cost it is given up first; never below 10 deg).
// Vertical: PSC_POSZ_P -> climb-rate target (WPNAV_SPEED_UP/DN) -> PSC_VELZ_P -> accel target ->
// PSC_ACCZ PID on measured earth-frame accel -> throttle (0.001 * output + hover) with angle
// boost. Units inside follow ArduPilot (cm, cm/s, cm/s/s) where the gains expect them.
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/estimator.hpp"
#include "core/control/param_table.hpp"
#include "core/control/pid.hpp"
#include "core/control/low_pass.hpp"
#include "core/control/quad_mixer.hpp"

namespace rvp::core {

struct PositionOutput {
  float roll_rad = 0.0f;
  float pitch_rad = 0.0f;
  float throttle = 0.0f;  // collective thrust fraction 0..1
  float accel_target_ned_mps2[3] = {0.0f, 0.0f, 0.0f};
  float vel_target_ned_mps[3] = {0.0f, 0.0f, 0.0f};
};

class PositionControl {
 public:
  void load_params(const ParamTable& params) noexcept;
  // Clears integrators/filters; the vertical integrator starts at i_z_throttle.
  void reset(float i_z_throttle = 0.0f) noexcept;
  void relax(float dt_s) noexcept;  // while landed: integrators decay

  // pos_target / vel_ff / accel_ff in NED (m, m/s, m/s/s); yaw_rad: heading used for the lean
  // angle rotation (the current heading); hover: learned hover thrust.
  PositionOutput update(const float pos_target_ned_m[3], const float vel_ff_ned_mps[3],
                        const float accel_ff_ned_mps2[3], const Estimator& est,
                        const MixerLimits& limits, float hover_throttle, float dt_s) noexcept;

 private:
  // The lean limit in force on the next update: min(ANGLE_MAX, altitude-hold limit).
  float lean_limit_rad() const noexcept;

  Pid vel_pid_[2];
  Pid accz_pid_;
  LowPass accz_meas_lpf_;
  float pos_xy_p_ = 1.0f, pos_z_p_ = 1.0f, vel_z_p_ = 5.0f;
  float accel_xy_cmss_ = 100.0f, accel_z_cmss_ = 250.0f;
  float speed_up_cms_ = 250.0f, speed_dn_cms_ = 150.0f;
  float angle_max_rad_ = 0.5236f;
  float lean_lim_tc_s_ = 1.0f;
  float althold_lean_max_rad_ = 1.5708f;  // filtered; starts unlimited (reset)
  bool last_lean_limited_ = false;
};

// ArduPilot-style square-root controller: linear (gain p) near zero error, sqrt(2 a |e|) far
// from it, so that a target approached at the returned rate is reached with deceleration <= a.
float sqrt_controller(float error, float p, float accel_max, float dt_s) noexcept;

}  // namespace rvp::core
