// RecordedSensors: the log's raw sensor readings as the autopilot would have read them tick by
// tick - each RawSensors record holds until the next (the IMU, read every tick, keeps its last
// recorded value); a slow sensor (GPS, baro, compass, rangefinder) keeps its last recorded
// reading through records that do not carry it, and is fresh only at the tick of a record that
// carries a fresh reading of it. Before the first record: an IMU at rest, nothing
// fresh. Used by the replayer (SensorSource::kRecorded) and the forensics' state replays.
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
