// CommandLag: the actuator input the on-board models are fed. Motors and servos do not follow a
// command at once (the plant's rotors lag ~30-50 ms, a rover's drive and steering ~60-120 ms),
// and the vehicle records only the commands, so the model sees the commands through a per-channel
// first-order lag identified with the coefficients (QuadCoefficients::motor_lag_s,
// RoverCoefficients::throttle_lag_s / steer_lag_s), plus one tick of delay:
//
//   z(t) = z(t−1) + a·(u(t−1) − z(t−1)),   a = 1 − exp(−dt / τ)   (a = 1 for τ <= 0)
//
// WHAT THE LOGGER AND THE REPLAYER MUST FEED THE MODEL: at tick t, push the command of the
// PREVIOUS tick u(t−1) and give the model the returned z(t): ŝ(t) = step(s(t−1), z(t), dt) and
// ṡ_m(t) = derivative(s(t), z(t)). One CommandLag per model instance, pushed exactly once per tick,
// reset() at start (the first push copies the command). Sysid fitted the coefficients this way.
//
// float32, core/math only, deterministic on every target.
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/sensor_frame.hpp"
#include "core/model/quad_model.hpp"
#include "core/model/rover_model.hpp"

namespace rvp::core::model {

class CommandLag {
 public:
  CommandLag() noexcept = default;
  // tau_s per channel (<= 0: no lag beyond the one-tick delay); dt_s > 0 the tick period.
  CommandLag(const float (&tau_s)[4], float dt_s) noexcept;

  // Absorbs the previous tick's command and returns the model input for this tick.
  ActuatorCommand push(const ActuatorCommand& previous_command) noexcept;
  void reset() noexcept { primed_ = false; }
  const ActuatorCommand& output() const noexcept { return z_; }

 private:
  float gain_[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  ActuatorCommand z_{};
  bool primed_ = false;
};

CommandLag quad_command_lag(const QuadCoefficients& c, float dt_s) noexcept;
CommandLag rover_command_lag(const RoverCoefficients& c, float dt_s) noexcept;

}  // namespace rvp::core::model
