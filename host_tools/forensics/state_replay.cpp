#include "host_tools/forensics/state_replay.hpp"

#include "core/control/math_shim.hpp"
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

}  // namespace

rvp::core::EstimatorConfig calibrated_config(const replay::ReplayInput& in) {
  rvp::core::ParamTable table(in.quad() ? rvp::core::Vehicle::kCopter : rvp::core::Vehicle::kRover);
  for (const replay::ReplayEvent& e : in.events) {
    if (e.kind == replay::ReplayEventKind::kArm) break;
    if (e.kind == replay::ReplayEventKind::kParamSet) (void)table.set(e.name.c_str(), e.value);
  }
  rvp::core::EstimatorConfig c;
  rvp::core::load_sensor_calibration(table, &c);
  c.gps_delay_s = table.get(rvp::core::ParamId::GPS_DELAY_MS) * 0.001f;  // as the autopilots load it
  return c;
}

namespace {

void step(Estimator& est, const Frames& fr, size_t k) {
  if (k == fr.arm_tick) est.end_alignment();
  est.update(fr.f[k], static_cast<float>(fr.dt_s));
}

StateReplaySample sample_of(const Estimator& est, const SensorFrame& f) {
  StateReplaySample s;
  s.t_s = static_cast<double>(f.t_us) * 1e-6;
  for (int i = 0; i < 3; ++i) {
    s.pos_ned_m[i] = est.state().pos_ned_m[i];
    s.vel_ned_mps[i] = est.state().vel_ned_mps[i];
    s.euler_rad[i] = est.state().euler_rad[i];
    s.accel_ned_mps2[i] = est.accel_ned_mps2()[i];
  }
  const auto& r = est.dcm();
  double a[3];
  for (int i = 0; i < 3; ++i) a[i] = static_cast<double>(f.imu.accel_body_mps2[i] - est.config().accel_offset_mps2[i]);
  for (int i = 0; i < 3; ++i) {
    s.sf_ned_mps2[i] = static_cast<double>(r[i][0]) * a[0] + static_cast<double>(r[i][1]) * a[1] + static_cast<double>(r[i][2]) * a[2];
  }
  s.sf_ned_mps2[2] += static_cast<double>(rvp::core::cm::kGravity_mps2);
  s.mag_heading_rad = std::nan("");
  for (double& m : s.mag_ned_ga) m = std::nan("");
  if (f.mag.fresh) {
    // As the estimator's heading correction: the calibrated field rotated to the earth frame.
    const auto& c = est.dcm();
    double mb[3];
    for (int i = 0; i < 3; ++i) mb[i] = static_cast<double>(f.mag.field_body_ga[i] + est.config().mag_offset_ga[i]);
    double* m_ne = s.mag_ned_ga;
    for (int i = 0; i < 3; ++i) {
      m_ne[i] = static_cast<double>(c[i][0]) * mb[0] + static_cast<double>(c[i][1]) * mb[1] + static_cast<double>(c[i][2]) * mb[2];
    }
    if (m_ne[0] * m_ne[0] + m_ne[1] * m_ne[1] > 1e-6) {
      s.mag_heading_rad = s.euler_rad[2] + static_cast<double>(est.config().mag_declination_rad) - std::atan2(m_ne[1], m_ne[0]);
    }
  }
  return s;
}

// r <- r * exp([w]x): a body rotation by the small angle vector w (rad), Rodrigues' formula.
void rotate(double r[3][3], const double w[3]) {
  const double th = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (!(th > 0.0)) return;
  const double k[3] = {w[0] / th, w[1] / th, w[2] / th};
  const double c = std::cos(th), sn = std::sin(th), vc = 1.0 - c;
  const double m[3][3] = {{c + k[0] * k[0] * vc, k[0] * k[1] * vc - k[2] * sn, k[0] * k[2] * vc + k[1] * sn},
                          {k[1] * k[0] * vc + k[2] * sn, c + k[1] * k[1] * vc, k[1] * k[2] * vc - k[0] * sn},
                          {k[2] * k[0] * vc - k[1] * sn, k[2] * k[1] * vc + k[0] * sn, c + k[2] * k[2] * vc}};
  double out[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[i][j] = r[i][0] * m[0][j] + r[i][1] * m[1][j] + r[i][2] * m[2][j];
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i][j] = out[i][j];
  }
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
    if (k % every == 0) out.push_back(sample_of(est, fr.f[k]));
  }
  return out;
}

std::vector<StateReplaySample> imu_track(const replay::ReplayInput& in, const EstimatorSources& before_arming,
                                         double t_end_s) {
  const Frames fr = frames_of(in, t_end_s);
  std::vector<StateReplaySample> out;
  if (fr.f.empty() || fr.arm_tick == ~0ull) return out;
  Estimator est;
  est.set_config(calibrated_config(in));
  est.set_sources(before_arming);
  double p[3] = {0.0, 0.0, 0.0}, v[3] = {0.0, 0.0, 0.0}, bias[3] = {0.0, 0.0, 0.0}, gyro_bias[3] = {0.0, 0.0, 0.0};
  double r[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  for (size_t k = 0; k < fr.f.size(); ++k) {
    step(est, fr, k);
    if (k < fr.arm_tick) continue;
    const SensorFrame& f = fr.f[k];
    StateReplaySample s = sample_of(est, f);
    if (k == fr.arm_tick) {
      for (int i = 0; i < 3; ++i) {
        p[i] = est.state().pos_ned_m[i];
        v[i] = est.state().vel_ned_mps[i];
        bias[i] = s.sf_ned_mps2[i] - s.accel_ned_mps2[i];
        gyro_bias[i] = static_cast<double>(est.gyro_bias_radps()[i]);
        for (int j = 0; j < 3; ++j) r[i][j] = static_cast<double>(est.dcm()[i][j]);
      }
    } else {
      double w[3];
      for (int i = 0; i < 3; ++i) w[i] = (static_cast<double>(f.imu.gyro_body_radps[i]) - gyro_bias[i]) * fr.dt_s;
      rotate(r, w);
    }
    double a[3];
    for (int i = 0; i < 3; ++i) a[i] = static_cast<double>(f.imu.accel_body_mps2[i] - est.config().accel_offset_mps2[i]);
    for (int i = 0; i < 3; ++i) {
      s.accel_ned_mps2[i] = r[i][0] * a[0] + r[i][1] * a[1] + r[i][2] * a[2] - bias[i];
      if (i == 2) s.accel_ned_mps2[i] += static_cast<double>(rvp::core::cm::kGravity_mps2);
      v[i] += s.accel_ned_mps2[i] * fr.dt_s;
      p[i] += v[i] * fr.dt_s;
      s.pos_ned_m[i] = p[i];
      s.vel_ned_mps[i] = v[i];
    }
    s.euler_rad[0] = std::atan2(r[2][1], r[2][2]);
    s.euler_rad[1] = -std::asin(std::max(-1.0, std::min(1.0, r[2][0])));
    s.euler_rad[2] = std::atan2(r[1][0], r[0][0]);
    out.push_back(s);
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
  EstimatorSources at_rest = anchor;  // the compass gives the heading the windows start from
  at_rest.mag = true;
  est.set_sources(at_rest);
  for (size_t k = 0; k + w < fr.f.size(); ++k) {
    if (k == fr.arm_tick) est.set_sources(anchor);
    step(est, fr, k);
    if (k < fr.arm_tick || (k - fr.arm_tick) % st != 0) continue;
    Estimator e = est;  // a copy continues with the restricted sources
    e.set_sources(sources);
    for (size_t j = k + 1; j <= k + w; ++j) step(e, fr, j);
    out.push_back(sample_of(e, fr.f[k + w]));
  }
  return out;
}

}  // namespace rvp::forensics
