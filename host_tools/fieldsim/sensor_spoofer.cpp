#include "host_tools/fieldsim/sensor_spoofer.hpp"

namespace rvp::fieldsim {

Eigen::Vector3d SensorSpoofer::offset_at(const SpoofAttack& a, double t_s, bool* growing) {
  *growing = false;
  const double dt = t_s - a.t0_s;
  if (dt < 0.0) return Eigen::Vector3d::Zero();
  if (a.duration_s > 0.0 && dt >= a.duration_s) return Eigen::Vector3d::Zero();
  if (!a.gradual) return a.vec;
  double mag = a.rate_per_s * dt;
  *growing = true;
  if (a.max_offset > 0.0 && mag >= a.max_offset) {
    mag = a.max_offset;
    *growing = false;
  }
  return a.vec * mag;
}

rvp::core::SensorFrame SensorSpoofer::apply(const rvp::core::SensorFrame& clean, double t_s) const {
  rvp::core::SensorFrame f = clean;
  for (const SpoofAttack& a : attacks_) {
    bool growing = false;
    const Eigen::Vector3d off = offset_at(a, t_s, &growing);
    if (off.isZero(0.0) && !growing) continue;
    auto add3 = [&off](float* v) {
      for (int i = 0; i < 3; ++i) v[i] = static_cast<float>(static_cast<double>(v[i]) + off[i]);
    };
    switch (a.sensor) {
      case rvp::proto::SENSOR_GPS:
        add3(f.gps.pos_ned_m);
        if (growing) {
          for (int i = 0; i < 3; ++i) {
            f.gps.vel_ned_mps[i] =
                static_cast<float>(static_cast<double>(f.gps.vel_ned_mps[i]) + a.vec[i] * a.rate_per_s);
          }
        }
        break;
      case rvp::proto::SENSOR_BARO:
        f.baro.alt_m = static_cast<float>(static_cast<double>(f.baro.alt_m) + off[0]);
        break;
      case rvp::proto::SENSOR_RANGEFINDER:
        f.range.dist_m = static_cast<float>(static_cast<double>(f.range.dist_m) + off[0]);
        break;
      case rvp::proto::SENSOR_GYRO: add3(f.imu.gyro_body_radps); break;
      case rvp::proto::SENSOR_ACCEL: add3(f.imu.accel_body_mps2); break;
      case rvp::proto::SENSOR_COMPASS: add3(f.mag.field_body_ga); break;
      case rvp::proto::SENSOR_UNKNOWN:
      case rvp::proto::Sensor_INT_MIN_SENTINEL_DO_NOT_USE_:
      case rvp::proto::Sensor_INT_MAX_SENTINEL_DO_NOT_USE_:
        break;
    }
  }
  return f;
}

}  // namespace rvp::fieldsim
