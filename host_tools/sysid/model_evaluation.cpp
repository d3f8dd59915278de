#include "host_tools/sysid/model_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "core/logger/observed_rates.hpp"
#include "core/logger/rate_policy.hpp"
#include "core/logger/step_deviation.hpp"
#include "core/math/basic.hpp"
#include "host_tools/sysid/lagged_commands.hpp"

namespace rvp::sysid {
namespace {

using rvp::core::VehicleState;

StateArray to_array(const VehicleState& s) {
  StateArray a{};
  for (size_t i = 0; i < 3; ++i) {
    a[i] = s.pos_ned_m[i];
    a[3 + i] = s.vel_ned_mps[i];
    a[6 + i] = s.euler_rad[i];
    a[9 + i] = s.rates_body_radps[i];
  }
  return a;
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

const char* state_name(int i) {
  static const char* names[12] = {"pos_n", "pos_e", "pos_d", "vel_n", "vel_e", "vel_d",
                                  "roll",  "pitch", "yaw",   "rate_p", "rate_q", "rate_r"};
  return i >= 0 && i < 12 ? names[i] : "?";
}

TraceEvaluation evaluate_trace(const rvp::core::model::IdentifiedModel& m, const ProfileTrace& t) {
  TraceEvaluation ev;
  ev.trace = &t;
  ev.measured = measure_derivative(t);
  const auto dt = static_cast<float>(t.dt_s());
  const std::vector<rvp::core::ActuatorCommand> z = lagged_commands(t, rvp::core::model::model_command_lag(m, dt));
  const size_t n = t.samples.size();
  std::vector<StateArray> raw(n);
  ev.state.resize(n);
  ev.one_step.assign(n, StateArray{});
  ev.logger_e.assign(n, StateArray{});
  const auto rate_hz = static_cast<uint32_t>(std::lround(1.0 / t.dt_s()));
  // E^i for E_max: the logger's ShadowPrediction (core/logger/step_deviation.hpp) against the
  // logger's observed state (core/logger/observed_rates.hpp: model-aided body rates), anchored at
  // every State record of the default base rate (the logger's own FixedRateSchedule) and carrying
  // no disturbance — the model's normal unaided drift over one base interval.
  const rvp::core::HeldDisturbance no_disturbance{};
  rvp::core::ShadowPrediction shadow(m.vehicle);
  rvp::core::ObservedRates observed(dt);
  VehicleState prev_obs{};
  rvp::core::FixedRateSchedule anchors(rate_hz, rvp::core::kDefaultStateRateMhz);
  for (size_t k = 0; k < n; ++k) {
    const VehicleState& s = t.samples[k].est;
    raw[k] = to_array(rvp::core::model::model_derivative(m, s, z[k]));
    ev.state[k] = to_array(s);
    const VehicleState obs =
        k == 0 ? observed.observe(s, nullptr, no_disturbance)
               : observed.observe(s, rvp::core::model::model_derivative(m, prev_obs, z[k]).rates_body_radps,
                                  no_disturbance);
    prev_obs = obs;
    if (k >= 1 && shadow.anchored()) {
      shadow.advance(rvp::core::model::model_derivative(m, shadow.state(), z[k]), no_disturbance, dt);
      float e[rvp::core::kStepStateCount];
      shadow.deviation(obs, e);
      for (size_t i = 0; i < 12; ++i) ev.logger_e[k][i] = e[i];
    }
    if (anchors.step()) shadow.anchor(obs);
    if (k == 0) continue;
    if (!ev.measured.valid[k]) continue;
    const StateArray pred = to_array(rvp::core::model::model_step(m, t.samples[k - 1].est, z[k], dt));
    for (size_t i = 0; i < 12; ++i) {
      double e = ev.state[k][i] - pred[i];
      if (i == 8) e = rvp::math::wrap_pi(static_cast<float>(e));
      ev.one_step[k][i] = std::fabs(e);
    }
  }
  ev.model = smooth_like_measured(raw, ev.measured.filter_width);
  return ev;
}

StateStats pooled_stats(rvp::core::model::ModelVehicle v, const std::vector<TraceEvaluation>& evals) {
  StateStats st;
  for (int i = 0; i < 12; ++i) {
    if (!rvp::core::model::model_uses_state(v, i)) continue;
    const auto ii = static_cast<size_t>(i);
    double sum = 0.0, n = 0.0;
    for (const TraceEvaluation& e : evals) {
      for (size_t k = 0; k < e.measured.d.size(); ++k) {
        if (e.measured.valid[k]) { sum += e.measured.d[k][ii]; n += 1.0; }
      }
    }
    const double mean = n > 0.0 ? sum / n : 0.0;
    double sse = 0.0, sst = 0.0, se_step = 0.0;
    double lo = 1e300, hi = -1e300;
    std::vector<double> dev;
    for (const TraceEvaluation& e : evals) {
      for (size_t k = 0; k < e.measured.d.size(); ++k) {
        if (!e.measured.valid[k]) continue;
        const double r = e.measured.d[k][ii] - e.model[k][ii];
        sse += r * r;
        sst += (e.measured.d[k][ii] - mean) * (e.measured.d[k][ii] - mean);
        se_step += e.one_step[k][ii] * e.one_step[k][ii];
        lo = std::min(lo, e.state[k][ii]);
        hi = std::max(hi, e.state[k][ii]);
        dev.push_back(e.logger_e[k][ii]);
      }
    }
    st.samples = dev.size();
    st.r2[ii] = sst > 0.0 ? 1.0 - sse / sst : 0.0;
    const double range = hi - lo;
    st.nrmse[ii] = dev.empty() || !(range > 0.0) ? 0.0 : std::sqrt(se_step / static_cast<double>(dev.size())) / range;
    std::sort(dev.begin(), dev.end());
    st.q1[ii] = quantile(dev, 0.25);
    st.q3[ii] = quantile(dev, 0.75);
    st.iqr[ii] = st.q3[ii] - st.q1[ii];
    st.e_max[ii] = st.q3[ii] + 1.5 * st.iqr[ii];
  }
  return st;
}

}  // namespace rvp::sysid
