#include "host_tools/replay/recorded_sensors.hpp"

#include "core/model/quad_model.hpp"

namespace rvp::replay {

RecordedSensors::RecordedSensors(const std::vector<RawSensorSample>& raw) : raw_(raw) {
  held_.frame.imu.accel_body_mps2[2] = -rvp::core::model::kGravityMps2;
}

const rvp::core::SensorFrame& RecordedSensors::at(uint64_t t_us) {
  while (next_ < raw_.size() && raw_[next_].t_us <= t_us) held_ = raw_[next_++];
  const bool fresh = held_.t_us == t_us && next_ > 0;
  frame_ = held_.frame;
  frame_.t_us = t_us;
  frame_.gps.fresh = fresh && held_.has_gps && held_.frame.gps.fresh;
  frame_.baro.fresh = fresh && held_.has_baro && held_.frame.baro.fresh;
  frame_.mag.fresh = fresh && held_.has_mag && held_.frame.mag.fresh;
  frame_.range.fresh = fresh && held_.has_range && held_.frame.range.fresh;
  return frame_;
}

}  // namespace rvp::replay
