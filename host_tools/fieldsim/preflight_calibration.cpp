#include "host_tools/fieldsim/preflight_calibration.hpp"

#include <cmath>

#include "host_tools/fieldsim/truth_state.hpp"

namespace rvp::fieldsim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kHoldS = 0.25;
constexpr double kRollsDeg[] = {0.0, 90.0, 180.0, 270.0};
constexpr double kPitchesDeg[] = {-60.0, 0.0, 60.0};
constexpr double kYawsDeg[] = {0.0, 120.0, 240.0};

// The vehicle held still in attitude q: no rates, specific force = gravity reaction in the body.
TruthState still_in(const Eigen::Quaterniond& q) {
  TruthState t;
  t.att_body_to_ned = q;
  t.rates_body_radps = Eigen::Vector3d::Zero();
  t.specific_force_body_mps2 = q.conjugate() * Eigen::Vector3d(0.0, 0.0, -kGravityMps2);
  t.on_ground = true;
  return t;
}

}  // namespace

PreflightCalibration calibrate_sensors(const SensorConfig& config, uint64_t seed) {
  SensorSuite sensors(config, seed);
  const auto hold_ticks = static_cast<uint64_t>(std::lround(kHoldS * config.control_rate_hz));
  std::vector<Eigen::Vector3d> mag, accel_means;
  uint64_t tick = 0;
  for (double roll : kRollsDeg) {
    for (double pitch : kPitchesDeg) {
      for (double yaw : kYawsDeg) {
        const TruthState still = still_in(quat_from_euler(roll * kDegToRad, pitch * kDegToRad, yaw * kDegToRad));
        Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
        for (uint64_t k = 0; k < hold_ticks; ++k, ++tick) {
          const rvp::core::SensorFrame f = sensors.sample(tick, still);
          const float* a = f.imu.accel_body_mps2;
          accel_sum += Eigen::Vector3d(a[0], a[1], a[2]);
          if (f.mag.fresh) mag.emplace_back(f.mag.field_body_ga[0], f.mag.field_body_ga[1], f.mag.field_body_ga[2]);
        }
        accel_means.push_back(accel_sum / static_cast<double>(hold_ticks));
      }
    }
  }
  PreflightCalibration out;
  out.compass = fit_sphere(mag);
  out.accelerometer = fit_sphere(accel_means);
  if (!out.compass.ok || !out.accelerometer.ok) return out;
  const char* axis = "XYZ";
  for (int i = 0; i < 3; ++i) {
    // ArduPilot adds COMPASS_OFS to the raw field (so it is minus the hard iron) and subtracts
    // INS_ACCOFFS from the raw specific force.
    out.params.push_back({std::string("COMPASS_OFS_") + axis[i], static_cast<float>(-1000.0 * out.compass.centre[i])});
  }
  for (int i = 0; i < 3; ++i) {
    out.params.push_back({std::string("INS_ACCOFFS_") + axis[i], static_cast<float>(out.accelerometer.centre[i])});
  }
  return out;
}

}  // namespace rvp::fieldsim
