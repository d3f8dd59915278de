#include "host_tools/replay/recorded_sensors.hpp"

#include "core/model/quad_model.hpp"

namespace rvp::replay {

RecordedSensors::RecordedSensors(const std::vector<RawSensorSample>& raw) : raw_(raw) {
  held_.frame.imu.accel_body_mps2[2] = -rvp::core::model::kGravityMps2;
}

void RecordedSensors::hold(const RawSensorSample& r) {
  // A record without a slow sensor leaves that sensor's last reading in place, as the vehicle's
  // sensor frame does (a compass of all zeros would read as a field along the calibration offset).
  RawSensorSample next = r;
  if (!r.has_gps) next.frame.gps = held_.frame.gps;
  if (!r.has_baro) next.frame.baro = held_.frame.baro;
  if (!r.has_mag) next.frame.mag = held_.frame.mag;
  if (!r.has_range) next.frame.range = held_.frame.range;
  held_ = next;
}

const rvp::core::SensorFrame& RecordedSensors::at(uint64_t t_us) {
  while (next_ < raw_.size() && raw_[next_].t_us <= t_us) hold(raw_[next_++]);
  const bool fresh = held_.t_us == t_us && next_ > 0;
  frame_ = held_.frame;
  frame_.t_us = t_us;
  // The IMU of a record is its mean over the ticks since the record before (proto/SPEC.md): a
  // tick takes it from the first record at or after it (the last record's past the end).
  if (held_.t_us != t_us && next_ < raw_.size() && next_ > 0) frame_.imu = raw_[next_].frame.imu;
  frame_.gps.fresh = fresh && held_.has_gps && held_.frame.gps.fresh;
  frame_.baro.fresh = fresh && held_.has_baro && held_.frame.baro.fresh;
  frame_.mag.fresh = fresh && held_.has_mag && held_.frame.mag.fresh;
  frame_.range.fresh = fresh && held_.has_range && held_.frame.range.fresh;
  return frame_;
}

}  // namespace rvp::replay
