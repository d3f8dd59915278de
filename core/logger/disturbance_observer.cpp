#include "core/logger/disturbance_observer.hpp"


namespace rvp::core {
namespace {

model::ModelVehicle model_vehicle(pb::VehicleType v) noexcept {
  switch (v) {
    case pb::VehicleType::kQuad: return model::ModelVehicle::kQuad;
    case pb::VehicleType::kRover: return model::ModelVehicle::kRover;
    case pb::VehicleType::kUnknown:
    case pb::VehicleType::kCar: break;
  }
  return model::ModelVehicle::kUnknown;
}

}  // namespace

DisturbanceObserver::DisturbanceObserver(const LoggerModel& model, uint32_t loop_rate_hz) noexcept
    : model_(model),
      // inv_dt = f_m is exact in binary32, so the finite difference is scaled exactly.
      dt_s_(1.0f / static_cast<float>(loop_rate_hz == 0u ? 1u : loop_rate_hz)),
      inv_dt_(static_cast<float>(loop_rate_hz == 0u ? 1u : loop_rate_hz)),
      shadow_(model_vehicle(model.vehicle)),
      observed_(dt_s_) {
  lag_ = model.vehicle == pb::VehicleType::kRover ? model::rover_command_lag(model.rover, dt_s_)
                                                  : model::quad_command_lag(model.quad, dt_s_);
}

VehicleState DisturbanceObserver::derivative(const VehicleState& s, const ActuatorCommand& u) const noexcept {
  switch (model_.vehicle) {
    case pb::VehicleType::kQuad: return model::quad_derivative(model_.quad, s, u);
    case pb::VehicleType::kRover: return model::rover_derivative(model_.rover, s, u);
    case pb::VehicleType::kUnknown:
    case pb::VehicleType::kCar: break;
  }
  return VehicleState{};  // no model: every motion counts as disturbance
}

DisturbanceEstimate DisturbanceObserver::update(const VehicleState& s, const ActuatorCommand& u) noexcept {
  DisturbanceEstimate est{};
  if (!has_prev_) {
    observed_.reset();
    (void)observed_.observe(s, nullptr, held_);
  } else {
    const ActuatorCommand z = lag_.push(prev_u_);
    // The model derivative at the previous OBSERVED state (raw position, velocity, attitude;
    // model-aided rates, observed_rates.hpp): what the filter and the shadow step with. d^ takes
    // its finite differences from the raw states.
    const VehicleState prev_obs = observed_.apply(prev_s_);
    const VehicleState deriv_prev = derivative(prev_obs, z);
    const HeldDisturbance d = step_disturbance(model_vehicle(model_.vehicle), prev_s_, deriv_prev, s, inv_dt_);
    for (int i = 0; i < 3; ++i) {
      sum_d_[i] += d.lin_accel_ned_mps2[i];
      sum_d_[3 + i] += d.ang_accel_body_radps2[i];
    }
    n_sum_ += 1u;
    const float inv_n = 1.0f / static_cast<float>(n_sum_);
    for (int i = 0; i < 3; ++i) {
      est.lin_accel_ned_mps2[i] = sum_d_[i] * inv_n;
      est.ang_accel_body_radps2[i] = sum_d_[3 + i] * inv_n;
    }
    const VehicleState obs = observed_.observe(s, deriv_prev.rates_body_radps, held_);
    if (!shadow_.anchored()) {
      shadow_.anchor(prev_obs);
    }
    // A shadow anchored since the last advance sits at prev_obs (every anchor here is the
    // observed s(t-1)): the model derivative there is deriv_prev, bit for bit — not evaluated twice.
    if (shadow_.fresh()) {
      shadow_.advance(deriv_prev, held_, dt_s_);
    } else {
      shadow_.advance(derivative(shadow_.state(), z), held_, dt_s_);
    }
    shadow_.deviation(obs, est.pred_err);
    est.valid = true;
  }
  prev_s_ = s;
  prev_u_ = u;
  has_prev_ = true;
  return est;
}

void DisturbanceObserver::hold(const DisturbanceEstimate& d) noexcept {
  for (int i = 0; i < 3; ++i) {
    held_.lin_accel_ned_mps2[i] = d.lin_accel_ned_mps2[i];
    held_.ang_accel_body_radps2[i] = d.ang_accel_body_radps2[i];
  }
  clear_mean();
  anchor();
}

}  // namespace rvp::core
