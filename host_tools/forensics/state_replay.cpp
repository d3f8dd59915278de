#include "host_tools/forensics/state_replay.hpp"

#include "core/control/param_table.hpp"
#include "core/control/sensor_calibration.hpp"
#include "host_tools/replay/recorded_sensors.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rvp::forensics {
namespace {

using rvp::core::Estimator;
using rvp::core::EstimatorSources;
using rvp::core::SensorFrame;

struct Frames {
  std::vector<SensorFrame> f;
  uint64_t arm_tick = ~0ull;
  double dt_s = 0.0025;
  uint64_t t0_us = 0;
};

// Per loop tick from the first raw record to t_end: the held recorded readings.
Frames frames_of(const replay::ReplayInput& in, double t_end_s) {
  Frames out;
  if (in.raw_sensors.empty() || in.boot.loop_rate_hz == 0) return out;
  const uint64_t period_us = 1000000ull / in.boot.loop_rate_hz;
  out.dt_s = static_cast<double>(period_us) * 1e-6;
  uint64_t end_us = in.t_end_us;
  if (t_end_s >= 0.0) end_us = std::min<uint64_t>(end_us, static_cast<uint64_t>(t_end_s * 1e6));
  out.t0_us = in.raw_sensors.front().t_us;
  uint64_t arm_us = ~0ull;
  for (const replay::ReplayEvent& e : in.events) {
    if (e.kind == replay::ReplayEventKind::kArm && e.value > 0.5f) { arm_us = e.t_us; break; }
  }
  replay::RecordedSensors recorded(in.raw_sensors);
  for (uint64_t t = out.t0_us; t <= end_us; t += period_us) {
    const SensorFrame& f = recorded.at(t);
    if (arm_us != ~0ull && t >= arm_us && out.arm_tick == ~0ull) out.arm_tick = out.f.size();
    out.f.push_back(f);
  }
  return out;
}

// The vehicle's sensor calibration as its log's parameter sets before the arming left it (the
// recorded readings are raw: the filter must correct them as the vehicle's did).
rvp::core::EstimatorConfig calibrated_config(const replay::ReplayInput& in) {
  rvp::core::ParamTable table(in.quad() ? rvp::core::Vehicle::kCopter : rvp::core::Vehicle::kRover);
  for (const replay::ReplayEvent& e : in.events) {
    if (e.kind == replay::ReplayEventKind::kArm) break;
    if (e.kind == replay::ReplayEventKind::kParamSet) (void)table.set(e.name.c_str(), e.value);
  }
  rvp::core::EstimatorConfig c;
  rvp::core::load_sensor_calibration(table, &c);
  return c;
}

void step(Estimator& est, const Frames& fr, size_t k) {
  if (k == fr.arm_tick) est.end_alignment();
  est.update(fr.f[k], static_cast<float>(fr.dt_s));
}

StateReplaySample sample_of(const Estimator& est, uint64_t t_us) {
  StateReplaySample s;
  s.t_s = static_cast<double>(t_us) * 1e-6;
  for (int i = 0; i < 3; ++i) {
    s.pos_ned_m[i] = est.state().pos_ned_m[i];
    s.euler_rad[i] = est.state().euler_rad[i];
  }
  return s;
}

}  // namespace

std::vector<StateReplaySample> replay_state(const replay::ReplayInput& in, const StateReplayOptions& o) {
  const Frames fr = frames_of(in, o.t_end_s);
  std::vector<StateReplaySample> out;
  Estimator est;
  est.set_config(calibrated_config(in));
  const bool anchored = o.restrict_from_s >= 0.0;
  est.set_sources(anchored ? o.anchor : o.sources);
  const size_t every = std::max<size_t>(1, static_cast<size_t>(std::lround(o.sample_every_s / fr.dt_s)));
  for (size_t k = 0; k < fr.f.size(); ++k) {
    if (anchored && static_cast<double>(fr.f[k].t_us) * 1e-6 >= o.restrict_from_s) est.set_sources(o.sources);
    step(est, fr, k);
    if (k % every == 0) out.push_back(sample_of(est, fr.f[k].t_us));
  }
  return out;
}

std::vector<StateReplaySample> windowed_replay(const replay::ReplayInput& in, const EstimatorSources& anchor,
                                               const EstimatorSources& sources, double window_s, double step_s,
                                               double t_end_s) {
  const Frames fr = frames_of(in, t_end_s);
  std::vector<StateReplaySample> out;
  if (fr.f.empty() || fr.arm_tick == ~0ull) return out;
  const size_t w = static_cast<size_t>(std::lround(window_s / fr.dt_s));
  const size_t st = std::max<size_t>(1, static_cast<size_t>(std::lround(step_s / fr.dt_s)));
  Estimator est;
  est.set_config(calibrated_config(in));
  est.set_sources(anchor);
  for (size_t k = 0; k + w < fr.f.size(); ++k) {
    step(est, fr, k);
    if (k < fr.arm_tick || (k - fr.arm_tick) % st != 0) continue;
    Estimator e = est;  // a copy continues with the restricted sources
    e.set_sources(sources);
    for (size_t j = k + 1; j <= k + w; ++j) step(e, fr, j);
    out.push_back(sample_of(e, fr.f[k + w].t_us));
  }
  return out;
}

}  // namespace rvp::forensics
