// step_deviation: one control step's disturbance estimate (paper Eq. 3) and one-step prediction
// deviation; ShadowPrediction (below): the deviation E^i of Eq. 4-5 that decides the logging rate —
// both shared by the on-board logger (DisturbanceObserver) and sysid's E_max profiling
// (host_tools/sysid/model_evaluation.cpp), so E_max and E are the same quantity.
// (The one-step e[] below is kept as a diagnostic; the rate uses ShadowPrediction.)
//
//   d^(t)   = (v(t) - v(t-1)) / dt - v_dot_m(s(t-1), z(t))        linear, NED   (Eq. 3)
//             (w(t) - w(t-1)) / dt - w_dot_m(s(t-1), z(t))        angular, body
//   s^(t)   = step(s(t-1), z(t)) + dt * [0, d_held_lin, 0, d_held_ang]   (explicit Euler)
//   E^i(t)  = |s^i(t) - s^i(t)|    (yaw difference wrapped to (-pi, pi])
//
// OUR READING OF EQ. 4-5: the point of adaptive logging is that the replayer regenerates what it
// can predict, and the replayer predicts with the model PLUS the most recently logged disturbance
// (zero-order hold, paper Algorithm 1; host_tools/replay/virtual_vehicle.cpp adds dt * d to the
// velocity and rate increments exactly as above). So the deviation that decides the rate is the
// one between the measured state and THAT prediction: d_held = the last d^ the logger logged. A
// steady wind is then predictable once it has been logged; only changes of the disturbance (gusts,
// turbulence, attacks), estimator corrections the model cannot explain, and model error raise
// alpha. In velocity and rates E^i = dt * |d^(t) - d_held| up to rounding; position and attitude
// (one Euler step from s(t-1)) do not depend on d_held. With d_held = 0 this is the plain
// one-step deviation |s(t) - step(s(t-1), z(t))|.
// Sysid profiles E_max at full rate: d_held(t) = d^(t-1), the smallest deviation the logger can
// see (at alpha = 1 every d^ is logged); a held sample older than one tick only deviates more,
// which is what raises alpha when the disturbance changes.
//
// `deriv_m` is the model derivative f(s(t-1), z(t)) (model::quad_derivative / rover_derivative /
// model_derivative), fed as core/model/command_lag.hpp prescribes. Rover: states the rover model
// does not predict (model::model_uses_state) have E^i = 0 and the planar-only disturbance
// components (linear D, angular p q) are 0 — the replayer zeroes the same ones.
// float32, core/math only: bit-identical on every target. Complexity O(12) / Allocates no /
// Callable from any context.
#pragma once
#include <cstdint>

#include "core/control/vehicle_state.hpp"
#include "core/model/identified_model.hpp"

namespace rvp::core {

inline constexpr uint32_t kStepStateCount = 12;  // StateIndex order (common.proto)

// The disturbance the replayer currently holds (NED linear, body angular).
struct HeldDisturbance {
  float lin_accel_ned_mps2[3];
  float ang_accel_body_radps2[3];
};

struct StepDeviation {
  HeldDisturbance d;              // d^(t), Eq. 3
  float e[kStepStateCount];       // E^i(t) against model + held disturbance
};

// dt_s: the tick period; rate_hz: 1 / dt_s as the caller holds it exactly (the loop rate), used to
// scale the finite difference.
// d^(t) alone (Eq. 3; the d member of step_deviation's result, bit for bit): what the logger
// needs each tick — the one-step e[] is a diagnostic it does not compute.
HeldDisturbance step_disturbance(model::ModelVehicle vehicle, const VehicleState& prev, const VehicleState& deriv_m,
                                 const VehicleState& now, float rate_hz) noexcept;

StepDeviation step_deviation(model::ModelVehicle vehicle, const VehicleState& prev, const VehicleState& deriv_m,
                             const VehicleState& now, const HeldDisturbance& held, float dt_s,
                             float rate_hz) noexcept;

// ---------------------------------------------------------------------------------------------
// ShadowPrediction — THE deviation E^i(t) that decides the logging rate (Eq. 4-5), shared by the
// logger (DisturbanceObserver) and sysid's E_max profiling (host_tools/sysid/model_evaluation.cpp).
//
//   anchor:   s^(t_a) = s~(t_a)                       at every record the replayer learns from
//   advance:  s^(t)   = step(s^(t-1), z(t)) + dt * [0, d_held, 0, d_held]    (explicit Euler,
//             the replayer's VirtualVehicle::step in the same operation order)
//   E^i(t)    = |s^(t)_i - s~(t)_i|  (shadow minus observed; yaw wrapped; rover: states its model does not use are 0)
//   s~(t)     = s(t) with model-aided body rates (observed_rates.hpp; see "what is measured" below)
//
// WHY NOT THE ONE-STEP DEVIATION (the definition before): |s(t) - step(s(t-1))| is dominated by
// per-tick estimator / gyro noise (velocity differences at 400 Hz), and E_max = Q3 + 1.5 IQR of
// that same noise puts alpha at ~0.3 per state — ~0.75 as the max over 12 states — in ANY flight,
// calm or not (measured: 50 % / 29 % reduction). The paper's intent is "low rate while the model
// predicts the vehicle": the replayer predicts open-loop from its last synchronisation with model
// + the last logged disturbance, so E is the drift of exactly that prediction. Measurement noise
// does not accumulate in it (it appears once, not divided by dt); an unlogged disturbance change
// does (linearly in velocity/rates, quadratically in position/attitude) and raises alpha until the
// logger logs it. Anchors: the logger re-anchors at every Disturbance sample and every State record
// (the replayer synchronises to State records; after a Disturbance sample the prediction it can
// make is new). E_max (sysid): the same shadow on the profile flights, anchored at every State
// record of the default base rate only and carrying NO disturbance (d_held = 0) — the model's
// normal unaided drift over one base interval, i.e. "the maximum deviation in normal situations"
// of the paper's model prediction. In flight the held disturbance removes what the replayer
// already knows, so a steady wind costs nothing once logged and a gust of the size of the
// profile's normal drift drives alpha to 1 (f_m).
// WHAT IS "MEASURED": both callers anchor the shadow at, and compare it with, the OBSERVED state
// (core/logger/observed_rates.hpp): s(t) with its body rates replaced by a model-aided
// first-order estimate (tau 25 ms). Against the raw gyro the rate E^i was |n(t) - n(t_a)| of
// the gyro white noise plus the drift, which kept alpha at ~0.3-0.4 in any flight (measured
// ~167 Disturbance samples/s on the quad missions); against the observed rates it is the drift
// plus ~1/4 of that noise (~48 samples/s), and an unpredicted angular acceleration still shows
// after ~tau.
// float32, core/math only. Complexity O(12) per call. Allocates no. Callable from: its owner.
class ShadowPrediction {
 public:
  explicit ShadowPrediction(model::ModelVehicle vehicle) noexcept : vehicle_(vehicle) {}
  void anchor(const VehicleState& s) noexcept {
    shadow_ = s;
    anchored_ = true;
    fresh_ = true;
  }
  void invalidate() noexcept { anchored_ = fresh_ = false; }
  bool anchored() const noexcept { return anchored_; }
  // Anchored and not advanced since: state() is the anchor state itself, so a derivative the
  // caller already has at that state can be reused (DisturbanceObserver: one model evaluation
  // instead of two on the tick after a re-anchor).
  bool fresh() const noexcept { return fresh_; }
  const VehicleState& state() const noexcept { return shadow_; }
  // One tick: deriv_m = the model derivative at state() with this tick's lagged command z(t).
  void advance(const VehicleState& deriv_m, const HeldDisturbance& held, float dt_s) noexcept;
  // E^i(t) of the advanced shadow against the measured state (kStepStateCount entries).
  void deviation(const VehicleState& now, float* e) const noexcept;

 private:
  model::ModelVehicle vehicle_;
  bool anchored_ = false;
  bool fresh_ = false;
  VehicleState shadow_{};
};

}  // namespace rvp::core
