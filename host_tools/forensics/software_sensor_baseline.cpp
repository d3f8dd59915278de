#include "host_tools/forensics/software_sensor_baseline.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "host_tools/forensics/percentile.hpp"

namespace rvp::forensics {
namespace {

struct Residual {
  double t_s;
  double value;
};

// The 99th percentile of the residuals in [t0, t1) (0 if none).
double normal_band(const std::vector<Residual>& r, double t0, double t1) {
  std::vector<double> v;
  for (const Residual& x : r) {
    if (x.t_s >= t0 && x.t_s < t1) v.push_back(x.value);
  }
  return percentile(std::move(v), 0.99);
}

std::optional<SoftwareSensorFinding> judge(ScgSensor s, const std::vector<Residual>& r, double t_arm_s,
                                           double t_accident_s) {
  const double band = normal_band(r, t_arm_s, 0.5 * (t_arm_s + t_accident_s));
  if (band <= 0.0) return std::nullopt;
  SoftwareSensorFinding f;
  f.sensor = s;
  f.threshold = kSoftwareSensorThresholdFactor * band;
  int run = 0;
  double run_start = 0.0;
  std::optional<double> start;
  for (const Residual& x : r) {
    if (x.t_s < t_arm_s || x.t_s > t_accident_s) continue;
    f.peak = std::max(f.peak, x.value);
    if (x.value > f.threshold) {
      if (run++ == 0) run_start = x.t_s;
      if (run >= kSoftwareSensorPersistSamples && !start) start = run_start;
    } else {
      run = 0;
    }
  }
  if (!start) return std::nullopt;
  f.start_s = *start;
  return f;
}

}  // namespace

SoftwareSensorResult software_sensor_baseline(const replay::ReplayInput& in, const replay::ReplayOutcome& vanilla) {
  SoftwareSensorResult out;
  if (vanilla.trace.empty()) return out;
  double t_arm_s = 0.0;
  for (const replay::ReplayEvent& e : in.events) {
    if (e.kind == replay::ReplayEventKind::kArm) { t_arm_s = static_cast<double>(e.t_us) * 1e-6; break; }
  }
  const double t_accident_s = in.accident.recorded_happened.value_or(false) ? in.accident.recorded_t_s
                                                                             : static_cast<double>(in.t_end_us) * 1e-6;
  std::vector<Residual> gps, baro, gyro;
  size_t k = 0;
  uint64_t prev_t_us = 0;
  bool have_prev = false;
  for (const replay::RawSensorSample& raw : in.raw_sensors) {
    // The recorded IMU is the mean since the previous record (proto/SPEC.md): compare it with the
    // virtual vehicle's mean body rates over the same ticks.
    double rate_sum[3] = {0.0, 0.0, 0.0};
    int rate_n = 0;
    while (k + 1 < vanilla.trace.size() && vanilla.trace[k + 1].t_us <= raw.t_us) {
      ++k;
      if (have_prev && vanilla.trace[k].t_us > prev_t_us) {
        for (int i = 0; i < 3; ++i) rate_sum[i] += static_cast<double>(vanilla.trace[k].state.rates_body_radps[i]);
        ++rate_n;
      }
    }
    prev_t_us = raw.t_us;
    have_prev = true;
    const rvp::core::VehicleState& s = vanilla.trace[k].state;
    const double t = static_cast<double>(raw.t_us) * 1e-6;
    const rvp::core::SensorFrame& f = raw.frame;
    if (raw.has_gps && f.gps.has_fix) {
      gps.push_back({t, std::hypot(f.gps.pos_ned_m[0] - s.pos_ned_m[0], f.gps.pos_ned_m[1] - s.pos_ned_m[1])});
    }
    if (raw.has_baro) baro.push_back({t, std::fabs(f.baro.alt_m + s.pos_ned_m[2])});
    double g2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double rate = rate_n > 0 ? rate_sum[i] / rate_n : static_cast<double>(s.rates_body_radps[i]);
      g2 += std::pow(static_cast<double>(f.imu.gyro_body_radps[i]) - rate, 2);
    }
    gyro.push_back({t, std::sqrt(g2)});
  }
  const std::pair<ScgSensor, const std::vector<Residual>*> sensors[] = {
      {ScgSensor::kGps, &gps}, {ScgSensor::kBaro, &baro}, {ScgSensor::kImu, &gyro}};
  for (const auto& [sensor, r] : sensors) {
    if (auto f = judge(sensor, *r, t_arm_s, t_accident_s)) out.flagged.push_back(*f);
  }
  std::sort(out.flagged.begin(), out.flagged.end(),
            [](const SoftwareSensorFinding& a, const SoftwareSensorFinding& b) { return a.start_s < b.start_s; });
  return out;
}

}  // namespace rvp::forensics
