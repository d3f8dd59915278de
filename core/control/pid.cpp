// Pid implementation (see pid.hpp for the semantics).
#include "core/control/pid.hpp"

#include "core/control/low_pass.hpp"
#include "core/control/math_shim.hpp"

namespace rvp::core {

float Pid::update(float target, float measured, float dt_s, bool limit_pos, bool limit_neg) noexcept {
  if (dt_s <= 0.0f) dt_s = 1.0e-3f;
  if (!primed_) {
    target_ = target;
    err_ = target - measured;
    deriv_ = 0.0f;
    primed_ = true;
  } else {
    target_ += low_pass_alpha(gains_.filt_t_hz, dt_s) * (target - target_);
    const float err_new = err_ + low_pass_alpha(gains_.filt_e_hz, dt_s) * ((target_ - measured) - err_);
    const float raw_deriv = (err_new - err_) / dt_s;
    deriv_ += low_pass_alpha(gains_.filt_d_hz, dt_s) * (raw_deriv - deriv_);
    err_ = err_new;
  }
  // Integrator with anti-windup: only move away from a saturated direction.
  const float di = gains_.i * err_ * dt_s;
  bool allow = (di > 0.0f && !limit_pos) || (di < 0.0f && !limit_neg);
  if (limit_pos && limit_neg && i_ * di < 0.0f) allow = true;  // saturated both ways: may shrink
  if (allow) i_ += di;
  i_ = cm::constrain(i_, -gains_.imax, gains_.imax);

  p_out_ = gains_.p * err_;
  d_out_ = gains_.d * deriv_;
  ff_out_ = gains_.ff * target_;
  return p_out_ + i_ + d_out_ + ff_out_;
}

void Pid::reset() noexcept {
  primed_ = false;
  i_ = 0.0f;
  err_ = deriv_ = target_ = 0.0f;
  p_out_ = d_out_ = ff_out_ = 0.0f;
}

void Pid::set_i(float i) noexcept { i_ = cm::constrain(i, -gains_.imax, gains_.imax); }

void Pid::relax_i(float dt_s, float tau_s) noexcept {
  if (tau_s <= dt_s) { i_ = 0.0f; return; }
  i_ -= i_ * (dt_s / tau_s);
}

}  // namespace rvp::core
