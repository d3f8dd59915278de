#include "host_tools/fieldsim/flight_event.hpp"

#include <cstdio>

namespace rvp::fieldsim {
namespace {
const char* reason_name(rvp::core::EventReason r) {
  switch (r) {
    case rvp::core::EventReason::kCommand: return "command";
    case rvp::core::EventReason::kCrashCheck: return "crash_check";
    case rvp::core::EventReason::kLandComplete: return "land_complete";
    case rvp::core::EventReason::kMissionComplete: return "mission_complete";
    case rvp::core::EventReason::kThrustLoss: return "thrust_loss";
    case rvp::core::EventReason::kGpsGlitch: return "gps_glitch";
  }
  return "unknown";
}
}  // namespace

void AutopilotEventLog::on_event(const rvp::core::Event& e) noexcept {
  FlightEvent f;
  f.t_us = e.t_us;
  f.source = "autopilot";
  f.scenario_id = cause_id_;
  f.malicious = cause_malicious_;
  f.attack = cause_attack_;
  char buf[96];
  switch (e.kind) {
    case rvp::core::EventKind::kParamSet:
      f.kind = "param_set";
      f.name = e.param_set.name;
      f.value = static_cast<double>(e.param_set.new_value);
      f.old_value = static_cast<double>(e.param_set.old_value);
      break;
    case rvp::core::EventKind::kModeChange:
      f.kind = "mode";
      f.value = e.mode_change.new_mode;
      f.old_value = e.mode_change.old_mode;
      f.detail = reason_name(e.mode_change.reason);
      break;
    case rvp::core::EventKind::kMissionItem:
    case rvp::core::EventKind::kMissionCurrent:
      f.kind = e.kind == rvp::core::EventKind::kMissionItem ? "mission_item" : "mission_current";
      f.value = e.mission.seq;
      std::snprintf(buf, sizeof buf, "cmd %u count %u x %.2f y %.2f z %.2f p %.2f",
                    static_cast<unsigned>(e.mission.cmd), static_cast<unsigned>(e.mission.count),
                    static_cast<double>(e.mission.x_m), static_cast<double>(e.mission.y_m),
                    static_cast<double>(e.mission.z_m), static_cast<double>(e.mission.param));
      f.detail = buf;
      break;
    case rvp::core::EventKind::kArm:
      f.kind = "arm";
      f.value = e.arm.armed ? 1.0 : 0.0;
      f.detail = reason_name(e.arm.reason);
      break;
  }
  events_.push_back(std::move(f));
}

}  // namespace rvp::fieldsim
