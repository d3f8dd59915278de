// Model evaluation over profile traces: the model's derivative ṡ_m against the measured ṡ
// (R² per state, the residual d̂ = ṡ − ṡ_m of paper Eq. 3), the one-step prediction deviation
// |s^i(t) − ŝ^i(t)| with ŝ(t) = step(s(t−1), z(t)) (yaw wrapped) for the NRMSE, and the logger's
// E^i(t) for E_max^i = Q3 + 1.5·IQR (paper Eq. 5 inputs): computed by the SAME core code the
// on-board logger uses (core/logger/step_deviation.hpp ShadowPrediction: the replayer's open-loop
// prediction since its last synchronisation; here anchored at the default 2 Hz State records and
// without disturbance: the model's normal unaided drift), so E_max and E are one quantity.
// The model is fed exactly as core/model/command_lag.hpp prescribes. Host only.
// Complexity O(samples · log samples) (quartiles sort) / Allocates per trace / any thread.
#pragma once
#include <array>
#include <vector>

#include "core/model/identified_model.hpp"
#include "host_tools/sysid/measured_derivative.hpp"
#include "host_tools/sysid/profile_trace.hpp"

namespace rvp::sysid {

struct TraceEvaluation {
  const ProfileTrace* trace = nullptr;
  MeasuredDerivative measured;
  std::vector<StateArray> model;     // ṡ_m, smoothed like the measurement
  std::vector<StateArray> one_step;  // |s − step(s(t−1), z(t))| per tick (0 where not valid)
  std::vector<StateArray> logger_e;  // E^i as the logger computes it (step_deviation.hpp)
  std::vector<StateArray> state;     // s (for NRMSE ranges)
};

TraceEvaluation evaluate_trace(const rvp::core::model::IdentifiedModel& m, const ProfileTrace& t);

struct StateStats {
  std::array<double, 12> r2{};      // derivative R² per state (0 for unused states)
  std::array<double, 12> nrmse{};   // one-step RMSE / range of the state
  std::array<double, 12> q1{}, q3{}, iqr{}, e_max{};
  size_t samples = 0;
};

// Pools the valid samples of all evaluations. Quartiles: linear interpolation between order
// statistics (type 7), on the sorted deviations: deterministic.
StateStats pooled_stats(rvp::core::model::ModelVehicle v, const std::vector<TraceEvaluation>& evals);

const char* state_name(int i);  // "pos_n", ..., "rate_r"

}  // namespace rvp::sysid
