// SensorSpoofer: the sensor-spoofing attacker. Host only.
//
// Holds the active spoofing attacks and applies them to the clean SensorFrame the sensor suite
// produced, giving the frame the autopilot reads. Gradual: offset = direction * rate * (t - t0),
// capped at max_offset, for duration_s (0 = to the end); GPS gradual spoofing also shifts the
// reported velocity by direction * rate while the offset grows (a consistent spoofer, as in the
// literature). Short (split-second): a constant offset during [t0, t0 + duration).
// Offsets are in the sensor's units and frame (see scenario.proto `Sensor`).
//
// Complexity O(active attacks) per tick; allocates when an attack is added.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/control/sensor_frame.hpp"
#include "scenario.pb.h"

namespace rvp::fieldsim {

struct SpoofAttack {
  rvp::proto::Sensor sensor = rvp::proto::SENSOR_UNKNOWN;
  bool gradual = false;
  Eigen::Vector3d vec = Eigen::Vector3d::Zero();  // unit direction (gradual) or offset (short)
  double rate_per_s = 0.0;
  double max_offset = 0.0;
  double t0_s = 0.0;
  double duration_s = 0.0;  // 0 = until the end (gradual only)
};

class SensorSpoofer {
 public:
  void add(const SpoofAttack& a) { attacks_.push_back(a); }
  bool empty() const { return attacks_.empty(); }

  // Returns the frame the autopilot reads at time t_s.
  rvp::core::SensorFrame apply(const rvp::core::SensorFrame& clean, double t_s) const;

  // Offset of attack `a` at time t (zero outside its window).
  static Eigen::Vector3d offset_at(const SpoofAttack& a, double t_s, bool* growing);

 private:
  std::vector<SpoofAttack> attacks_;
};

}  // namespace rvp::fieldsim
