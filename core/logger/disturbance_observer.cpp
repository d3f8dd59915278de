#include "core/logger/disturbance_observer.hpp"

#include "core/math/basic.hpp"

namespace rvp::core {
namespace {

// StateIndex entries the rover model predicts: pos N E, vel N E, yaw, yaw rate.
constexpr bool kRoverStateUsed[kLoggedStateCount] = {true,  true,  false, true,  true,  false,
                                                     false, false, true,  false, false, true};

void flatten(const VehicleState& s, float out[kLoggedStateCount]) noexcept {
  for (int i = 0; i < 3; ++i) {
    out[i] = s.pos_ned_m[i];
    out[3 + i] = s.vel_ned_mps[i];
    out[6 + i] = s.euler_rad[i];
    out[9 + i] = s.rates_body_radps[i];
  }
}

}  // namespace

DisturbanceObserver::DisturbanceObserver(const LoggerModel& model, uint32_t loop_rate_hz) noexcept
    : model_(model),
      // inv_dt = f_m is exact in binary32, so the finite difference is scaled exactly.
      dt_s_(1.0f / static_cast<float>(loop_rate_hz == 0u ? 1u : loop_rate_hz)),
      inv_dt_(static_cast<float>(loop_rate_hz == 0u ? 1u : loop_rate_hz)) {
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
  if (has_prev_) {
    const ActuatorCommand z = lag_.push(prev_u_);
    const VehicleState d = derivative(prev_s_, z);
    // Prediction s^(t): the explicit-Euler step of quad_step / rover_step, written out so the
    // derivative is evaluated once and shared with Eq. 3.
    VehicleState pred{};
    for (int i = 0; i < 3; ++i) {
      pred.pos_ned_m[i] = prev_s_.pos_ned_m[i] + dt_s_ * d.pos_ned_m[i];
      pred.vel_ned_mps[i] = prev_s_.vel_ned_mps[i] + dt_s_ * d.vel_ned_mps[i];
      pred.euler_rad[i] = prev_s_.euler_rad[i] + dt_s_ * d.euler_rad[i];
      pred.rates_body_radps[i] = prev_s_.rates_body_radps[i] + dt_s_ * d.rates_body_radps[i];
      est.lin_accel_ned_mps2[i] = (s.vel_ned_mps[i] - prev_s_.vel_ned_mps[i]) * inv_dt_ - d.vel_ned_mps[i];
      est.ang_accel_body_radps2[i] =
          (s.rates_body_radps[i] - prev_s_.rates_body_radps[i]) * inv_dt_ - d.rates_body_radps[i];
    }
    float now[kLoggedStateCount];
    float predicted[kLoggedStateCount];
    flatten(s, now);
    flatten(pred, predicted);
    for (uint32_t i = 0; i < kLoggedStateCount; ++i) {
      est.pred_err[i] = math::fabs(now[i] - predicted[i]);
    }
    est.pred_err[8] = math::fabs(math::wrap_pi(now[8] - predicted[8]));  // yaw across +-pi
    if (model_.vehicle == pb::VehicleType::kRover) {
      for (uint32_t i = 0; i < kLoggedStateCount; ++i) {
        if (!kRoverStateUsed[i]) {
          est.pred_err[i] = 0.0f;
        }
      }
      est.lin_accel_ned_mps2[2] = 0.0f;
      est.ang_accel_body_radps2[0] = 0.0f;
      est.ang_accel_body_radps2[1] = 0.0f;
    }
    est.valid = true;
  }
  prev_s_ = s;
  prev_u_ = u;
  has_prev_ = true;
  return est;
}

}  // namespace rvp::core
