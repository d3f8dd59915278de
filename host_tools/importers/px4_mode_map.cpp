// The nav_state table (see px4_mode_map.hpp).
#include "host_tools/importers/px4_mode_map.hpp"

#include "core/control/copter_mode.hpp"

namespace rvp::importers {
namespace {

struct ModeRow {
  int nav_state;
  const char* name;
  int copter;  // -1: none
  int rover;
};

using rvp::core::CopterMode;
using rvp::core::RoverMode;
constexpr int c(CopterMode m) { return static_cast<int>(m); }
constexpr int r(RoverMode m) { return static_cast<int>(m); }

constexpr ModeRow kRows[] = {
    {0, "MANUAL", c(CopterMode::kStabilize), r(RoverMode::kManual)},
    {1, "ALTCTL", c(CopterMode::kAltHold), -1},
    {2, "POSCTL", c(CopterMode::kLoiter), -1},
    {3, "AUTO_MISSION", c(CopterMode::kAuto), r(RoverMode::kAuto)},
    {4, "AUTO_LOITER", c(CopterMode::kLoiter), r(RoverMode::kHold)},
    {5, "AUTO_RTL", c(CopterMode::kRtl), r(RoverMode::kRtl)},
    {10, "ACRO", -1, -1},
    {12, "DESCEND", c(CopterMode::kLand), -1},
    {13, "TERMINATION", -1, -1},
    {14, "OFFBOARD", c(CopterMode::kGuided), r(RoverMode::kGuided)},
    {15, "STAB", c(CopterMode::kStabilize), -1},
    {17, "AUTO_TAKEOFF", c(CopterMode::kGuided), -1},
    {18, "AUTO_LAND", c(CopterMode::kLand), -1},
    {19, "AUTO_FOLLOW_TARGET", -1, -1},
    {20, "AUTO_PRECLAND", c(CopterMode::kLand), -1},
    {21, "ORBIT", -1, -1},
    {22, "AUTO_VTOL_TAKEOFF", -1, -1},
};

const ModeRow* row(int nav_state) {
  for (const ModeRow& m : kRows) {
    if (m.nav_state == nav_state) return &m;
  }
  return nullptr;
}

}  // namespace

std::optional<uint8_t> map_px4_nav_state(int nav_state, ImportedVehicle vehicle) {
  const ModeRow* m = row(nav_state);
  if (m == nullptr) return std::nullopt;
  const int mode = vehicle == ImportedVehicle::kQuad ? m->copter : m->rover;
  if (mode < 0) return std::nullopt;
  return static_cast<uint8_t>(mode);
}

std::string px4_nav_state_name(int nav_state) {
  const ModeRow* m = row(nav_state);
  return m != nullptr ? m->name : "nav_state " + std::to_string(nav_state);
}

}  // namespace rvp::importers
