// Mission: a fixed-capacity list of mission items (MAV_CMD subset) in the local NED frame of
// SensorFrame (x north, y east of the origin; altitude above the origin, positive up).
// A WAYPOINT/LOITER_TIME altitude <= 0 means "keep the previous item's altitude". Value type: copy it freely (~0.8 KB). Complexity of every method O(1) except
// clear(); Allocates no; Callable from anywhere.
#pragma once

#include <cstdint>

#include "hal/status.hpp"

namespace rvp::core {

// MAV_CMD numbers.
enum class MissionCmd : uint16_t {
  kWaypoint = 16,     // fly to (x, y, alt); param = hold time s at the waypoint (copter)
  kLoiterTime = 19,   // go to (x, y, alt) and hold there for param seconds
  kRtl = 20,          // return to launch (copter: climb to RTL_ALT, fly home, land)
  kLand = 21,         // land at (x, y), or where the vehicle is if `here`
  kTakeoff = 22,      // climb to alt above home at the current horizontal position
};

struct MissionItem {
  MissionCmd cmd;
  float x_m;    // north of the origin
  float y_m;    // east of the origin
  float alt_m;  // above the origin, positive up (ignored by the rover)
  float param;  // hold/loiter time s; ignored otherwise
  bool here;    // LAND / LOITER_TIME: use the current position instead of (x, y)
};

class Mission {
 public:
  static constexpr uint16_t kCapacity = 32;

  [[nodiscard]] Status add(const MissionItem& item) noexcept {
    if (count_ >= kCapacity) return Status::kNoSpace;
    items_[count_++] = item;
    return Status::kOk;
  }
  void clear() noexcept { count_ = 0; }
  uint16_t size() const noexcept { return count_; }
  bool empty() const noexcept { return count_ == 0; }
  // Precondition: i < size().
  const MissionItem& operator[](uint16_t i) const noexcept { return items_[i]; }

  // Helpers for building missions in tests, scenarios and tools.
  static MissionItem waypoint(float x_m, float y_m, float alt_m, float hold_s = 0.0f) noexcept {
    return MissionItem{MissionCmd::kWaypoint, x_m, y_m, alt_m, hold_s, false};
  }
  static MissionItem takeoff(float alt_m) noexcept {
    return MissionItem{MissionCmd::kTakeoff, 0.0f, 0.0f, alt_m, 0.0f, true};
  }
  static MissionItem land_here() noexcept {
    return MissionItem{MissionCmd::kLand, 0.0f, 0.0f, 0.0f, 0.0f, true};
  }
  static MissionItem rtl() noexcept { return MissionItem{MissionCmd::kRtl, 0.0f, 0.0f, 0.0f, 0.0f, true}; }
  static MissionItem loiter_time(float x_m, float y_m, float alt_m, float time_s) noexcept {
    return MissionItem{MissionCmd::kLoiterTime, x_m, y_m, alt_m, time_s, false};
  }

 private:
  MissionItem items_[kCapacity] = {};
  uint16_t count_ = 0;
};

}  // namespace rvp::core
