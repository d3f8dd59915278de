// Grey-box identification of the on-board models (core/model) from profile traces (paper §III-A).
// Host only; reads nothing but the traces (never the field simulator's plant constants).
//
// Method: equation error. The models are linear in their lumped coefficients for a fixed input
// lag, so for each candidate lag the coefficients follow from linear least squares
// (least_squares.hpp) of the measured derivative (measured_derivative.hpp) on the model's
// regressors, both smoothed by the same zero-phase filter, over the valid samples of all fit
// traces; the lag is chosen by a deterministic 1-D search (coarse grid, then a fine grid around
// the best) minimising Σ(1 − R²) over the affected axes (variable projection).
//   quad: stage 1, thrust curve and drag: the three NED axes stacked, columns −R·e_z·Σz,
//         −R·e_z·Σz², −v_xy, −v_z ⇒ k_T = k_lin + k_sq, e = k_sq / k_T (clamped to [0, 1], refit
//         if clamped); stage 2, attitude: roll and pitch stacked with a shared rate damping, yaw
//         alone, on the thrust curve of stage 1. One motor lag for all four motors.
//   rover: forward (f_x + r·v_l on throttle and −v_f, throttle lag), lateral (f_y − r·v_f on
//         −v_l, c_l bounded below by 0), yaw (ṙ on v_f·steering/v̄, −r/v̄, −|v_f|·r and κ³,
//         steering lag).
// Regressors of a differenced target (angular accelerations) also pass through the centred
// difference's response (signal_filter.hpp), as the model side does in model_evaluation.
// Deterministic: fixed grids, fixed row order, QR; identical traces give identical bits.
// Complexity O(lag candidates · samples) / Allocates per trace / any thread.
#pragma once
#include <string>
#include <vector>

#include "core/model/identified_model.hpp"
#include "host_tools/sysid/measured_derivative.hpp"
#include "host_tools/sysid/profile_trace.hpp"

namespace rvp::sysid {

struct FitTrace {
  const ProfileTrace* trace;
  MeasuredDerivative measured;
};

struct AxisFit {
  std::string axis;  // e.g. "accel_n", "rate_p"
  double r2 = 0.0;   // equation-error R² on the fit traces
  size_t rows = 0;
};

struct IdentificationReport {
  std::vector<AxisFit> axes;
  std::vector<std::pair<double, double>> lag_scan_s;  // (lag, Σ(1 − R²)) per candidate, quad motors / rover throttle
  std::vector<std::pair<double, double>> steer_lag_scan_s;  // rover only
  size_t samples = 0;
};

// All traces must be of `vehicle` and share one rate; throws std::runtime_error naming the trace
// otherwise, or when the profile is too short / not exciting enough.
rvp::core::model::IdentifiedModel identify(rvp::proto::VehicleType vehicle,
                                           const std::vector<FitTrace>& fit,
                                           IdentificationReport* report);

}  // namespace rvp::sysid
