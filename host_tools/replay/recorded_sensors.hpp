// RecordedSensors: the log's raw sensor readings as the autopilot would have read them tick by
// tick. The IMU of a RawSensors record is the mean of the readings since the record before
// (proto/SPEC.md; core/logger/imu_interval_mean.hpp), so every tick after one record up to and
// including the next reads the next record's IMU (integrating the ticks gives the logged delta
// angle / delta velocity); past the last record its IMU holds. A slow sensor (GPS, baro,
// compass, rangefinder) keeps its last recorded reading through records that do not carry it, and
// is fresh only at the tick of a record that carries a fresh reading of it. Before the first
// record: an IMU at rest, nothing fresh. Used by the replayer (SensorSource::kRecorded) and the forensics' state replays.
// Host only. O(records) over a replay; allocates no.
#pragma once
#include <cstdint>
#include <vector>

#include "core/control/sensor_frame.hpp"
#include "host_tools/replay/replay_input.hpp"

namespace rvp::replay {

class RecordedSensors {
 public:
  explicit RecordedSensors(const std::vector<RawSensorSample>& raw);
  // The held readings at tick t_us (t_us non-decreasing from call to call).
  const rvp::core::SensorFrame& at(uint64_t t_us);

 private:
  void hold(const RawSensorSample& r);

  const std::vector<RawSensorSample>& raw_;
  size_t next_ = 0;
  RawSensorSample held_{};
  rvp::core::SensorFrame frame_{};
};

}  // namespace rvp::replay
