// Pid: the PID+FF controller used by every loop, modelled on ArduPilot's AC_PID semantics
// (own implementation): target and error low-pass filters (FLTT, FLTE), D on the filtered error
// with its own filter (FLTD), integrator clamped to +-IMAX and frozen in the direction in which
// the actuator is saturated (anti-windup from the mixer's limit flags), feed-forward FF * target.
// output = P*err + I + D*d(err)/dt + FF*target.
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

namespace rvp::core {

struct PidGains {
  float p = 0.0f;
  float i = 0.0f;
  float d = 0.0f;
  float ff = 0.0f;
  float imax = 0.0f;        // |I term| <= imax (output units)
  float filt_t_hz = 0.0f;   // target filter, 0 = off
  float filt_e_hz = 0.0f;   // error filter, 0 = off
  float filt_d_hz = 0.0f;   // derivative filter, 0 = off
};

class Pid {
 public:
  void set_gains(const PidGains& gains) noexcept { gains_ = gains; }
  const PidGains& gains() const noexcept { return gains_; }

  // One step. limit_pos/limit_neg: the actuator downstream is saturated in that direction, so
  // the integrator may only move away from it.
  float update(float target, float measured, float dt_s, bool limit_pos = false,
               bool limit_neg = false) noexcept;

  void reset() noexcept;          // filters and integrator
  void reset_i() noexcept { i_ = 0.0f; }
  void set_i(float i) noexcept;   // clamped to imax
  // Integrator decays towards zero with time constant tau_s (used while landed).
  void relax_i(float dt_s, float tau_s) noexcept;

  float p_term() const noexcept { return p_out_; }
  float i_term() const noexcept { return i_; }
  float d_term() const noexcept { return d_out_; }
  float ff_term() const noexcept { return ff_out_; }
  float error() const noexcept { return err_; }

 private:
  PidGains gains_;
  float target_ = 0.0f;
  float err_ = 0.0f;
  float deriv_ = 0.0f;
  float i_ = 0.0f;
  float p_out_ = 0.0f, d_out_ = 0.0f, ff_out_ = 0.0f;
  bool primed_ = false;
};

}  // namespace rvp::core
