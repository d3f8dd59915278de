#include "core/logger/step_deviation.hpp"

#include "core/math/basic.hpp"

namespace rvp::core {
namespace {

void flatten(const VehicleState& s, float out[kStepStateCount]) noexcept {
  for (int i = 0; i < 3; ++i) {
    out[i] = s.pos_ned_m[i];
    out[3 + i] = s.vel_ned_mps[i];
    out[6 + i] = s.euler_rad[i];
    out[9 + i] = s.rates_body_radps[i];
  }
}

// The model's explicit Euler step plus the held disturbance's share of the velocity and rate
// increments: the replayer's VirtualVehicle::step in the same operation order.
VehicleState euler_step(const VehicleState& s, const VehicleState& deriv_m, const HeldDisturbance& held,
                        float dt_s) noexcept {
  VehicleState n{};
  for (int i = 0; i < 3; ++i) {
    n.pos_ned_m[i] = s.pos_ned_m[i] + dt_s * deriv_m.pos_ned_m[i];
    n.vel_ned_mps[i] = s.vel_ned_mps[i] + dt_s * deriv_m.vel_ned_mps[i];
    n.euler_rad[i] = s.euler_rad[i] + dt_s * deriv_m.euler_rad[i];
    n.rates_body_radps[i] = s.rates_body_radps[i] + dt_s * deriv_m.rates_body_radps[i];
    n.vel_ned_mps[i] += dt_s * held.lin_accel_ned_mps2[i];
    n.rates_body_radps[i] += dt_s * held.ang_accel_body_radps2[i];
  }
  return n;
}

// |measured - predicted| per state (yaw wrapped across +-pi); 0 for states the rover's model
// does not use.
void state_deviation(model::ModelVehicle vehicle, const VehicleState& now, const VehicleState& pred,
                     float e[kStepStateCount]) noexcept {
  float measured[kStepStateCount];
  float predicted[kStepStateCount];
  flatten(now, measured);
  flatten(pred, predicted);
  for (uint32_t i = 0; i < kStepStateCount; ++i) {
    e[i] = math::fabs(measured[i] - predicted[i]);
  }
  e[8] = math::fabs(math::wrap_pi(measured[8] - predicted[8]));
  if (vehicle == model::ModelVehicle::kRover) {
    for (uint32_t i = 0; i < kStepStateCount; ++i) {
      if (!model::model_uses_state(vehicle, static_cast<int>(i))) {
        e[i] = 0.0f;
      }
    }
  }
}

}  // namespace

HeldDisturbance step_disturbance(model::ModelVehicle vehicle, const VehicleState& prev, const VehicleState& deriv_m,
                                 const VehicleState& now, float rate_hz) noexcept {
  HeldDisturbance d{};
  for (int i = 0; i < 3; ++i) {
    d.lin_accel_ned_mps2[i] = (now.vel_ned_mps[i] - prev.vel_ned_mps[i]) * rate_hz - deriv_m.vel_ned_mps[i];
    d.ang_accel_body_radps2[i] =
        (now.rates_body_radps[i] - prev.rates_body_radps[i]) * rate_hz - deriv_m.rates_body_radps[i];
  }
  if (vehicle == model::ModelVehicle::kRover) {
    d.lin_accel_ned_mps2[2] = 0.0f;
    d.ang_accel_body_radps2[0] = 0.0f;
    d.ang_accel_body_radps2[1] = 0.0f;
  }
  return d;
}

StepDeviation step_deviation(model::ModelVehicle vehicle, const VehicleState& prev, const VehicleState& deriv_m,
                             const VehicleState& now, const HeldDisturbance& held, float dt_s,
                             float rate_hz) noexcept {
  StepDeviation out{};
  out.d = step_disturbance(vehicle, prev, deriv_m, now, rate_hz);
  state_deviation(vehicle, now, euler_step(prev, deriv_m, held, dt_s), out.e);
  return out;
}

void ShadowPrediction::advance(const VehicleState& deriv_m, const HeldDisturbance& held, float dt_s) noexcept {
  VehicleState n = euler_step(shadow_, deriv_m, held, dt_s);
  n.euler_rad[2] = math::wrap_pi(n.euler_rad[2]);
  if (vehicle_ == model::ModelVehicle::kRover) {  // planar, as the replayer's rover
    n.vel_ned_mps[2] = 0.0f;
    n.rates_body_radps[0] = 0.0f;
    n.rates_body_radps[1] = 0.0f;
  }
  shadow_ = n;
  fresh_ = false;
}

void ShadowPrediction::deviation(const VehicleState& now, float* e) const noexcept {
  state_deviation(vehicle_, now, shadow_, e);
}

}  // namespace rvp::core
