#include "core/hil/hil_vehicle.hpp"

#include <cstring>

namespace rvp::core::hil {

bool copter_mode_from_name(const char* name, CopterMode* out) noexcept {
  struct Entry {
    const char* name;
    CopterMode mode;
  };
  static constexpr Entry kModes[] = {{"AUTO", CopterMode::kAuto},     {"LOITER", CopterMode::kLoiter},
                                     {"HOLD", CopterMode::kLoiter},   {"LAND", CopterMode::kLand},
                                     {"RTL", CopterMode::kRtl},       {"GUIDED", CopterMode::kGuided}};
  for (const Entry& e : kModes) {
    if (std::strcmp(name, e.name) == 0) {
      *out = e.mode;
      return true;
    }
  }
  return false;
}

HilVehicle::HilVehicle(CopterAutopilot& autopilot, AdaptiveLogger& logger) noexcept
    : ap_(autopilot), logger_(logger) {
  ap_.set_event_sink(&logger_);
}

Status HilVehicle::apply(const HilCommand& c) noexcept {
  switch (c.kind) {
    case HilCommandKind::kParamSet:
      (void)ap_.set_param(c.name, c.value, c.t_us);
      return Status::kOk;
    case HilCommandKind::kSetMode: {
      CopterMode m;
      // fly() refuses an unknown name before it reaches the autopilot, so it is never recorded.
      if (!copter_mode_from_name(c.name, &m)) return Status::kCorrupt;
      (void)ap_.set_mode(m, c.t_us);
      return Status::kOk;
    }
    case HilCommandKind::kArm:
      (void)(c.arm ? ap_.arm(c.t_us) : ap_.disarm(c.t_us));
      return Status::kOk;
    case HilCommandKind::kMissionItem:
      if (c.index != pending_.size()) return Status::kCorrupt;
      return pending_.add(c.item);
    case HilCommandKind::kMissionLoad:
      if (c.index != pending_.size()) return Status::kCorrupt;
      ap_.load_mission(pending_, c.t_us);
      pending_.clear();
      return Status::kOk;
  }
  return Status::kCorrupt;
}

}  // namespace rvp::core::hil
