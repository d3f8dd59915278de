#include "host_tools/forensics/mayday_baseline.hpp"

#include <algorithm>
#include <array>

#include "host_tools/forensics/percentile.hpp"

namespace rvp::forensics {
namespace {

using rvp::fieldsim::Controller;
using rvp::fieldsim::ControllerSample;

// The controllers in dependency order, upstream first: each one's reference is computed from the
// output of the one before it (the rover's speed loop is fed by navigation's speed demand). The
// graph is connected, so a corruption anywhere can reach every controller: through the
// references downstream and through the vehicle's motion upstream.
const std::vector<Controller>& controllers(bool rover) {
  static const std::vector<Controller> copter = {Controller::kPosition, Controller::kVelocity,
                                                 Controller::kAttitude, Controller::kRate};
  static const std::vector<Controller> rover_order = {Controller::kNavigation, Controller::kSpeed,
                                                      Controller::kSteering};
  return rover ? rover_order : copter;
}

// Below these an error is noise whatever the normal band says (m, m/s, rad, rad/s, m, m/s, rad/s).
constexpr std::array<double, rvp::fieldsim::kControllerCount> kFloor = {0.05, 0.05, 0.01, 0.05, 0.05, 0.05, 0.05};

size_t idx(Controller c) { return static_cast<size_t>(c); }

MaydayControllerState judge(const std::vector<ControllerSample>& trace, Controller c, double t_first_s,
                            double accident_t_s) {
  MaydayControllerState st;
  st.controller = c;
  const double t_normal_end_s = 0.5 * (t_first_s + accident_t_s);
  std::vector<double> normal;
  for (const ControllerSample& s : trace) {
    if (s.active && s.t_s >= t_first_s && s.t_s < t_normal_end_s) normal.push_back(static_cast<double>(s.error[idx(c)]));
  }
  st.threshold = std::max(kFloor[idx(c)], kMaydayThresholdFactor * percentile(normal, 0.99));
  // Walk back from the accident: the episode must reach into the recent window, and it extends
  // backwards while abnormal ticks are at most kMaydayBridgeS apart.
  std::optional<double> earliest, latest;
  for (auto it = trace.rbegin(); it != trace.rend(); ++it) {
    if (it->t_s > accident_t_s || !it->active) continue;
    const bool above = static_cast<double>(it->error[idx(c)]) > st.threshold;
    if (!latest) {
      if (it->t_s < accident_t_s - kMaydayRecentS) break;
      if (above) latest = earliest = it->t_s;
      continue;
    }
    if (*earliest - it->t_s > kMaydayBridgeS) break;
    if (above) earliest = it->t_s;
  }
  if (earliest) {
    st.abnormal = true;
    st.onset_s = *earliest;
  }
  return st;
}

}  // namespace

MaydayResult mayday_baseline(const std::vector<ControllerSample>& trace, bool rover, double accident_t_s) {
  MaydayResult out;
  double t_first_s = accident_t_s;
  for (const ControllerSample& s : trace) {
    if (s.active) { t_first_s = s.t_s; break; }
  }
  for (Controller c : controllers(rover)) {
    const MaydayControllerState st = judge(trace, c, t_first_s, accident_t_s);
    out.traced.push_back(st);
    // Strictly earlier: on a tie the upstream controller, where the deviation shows, stays.
    if (st.abnormal && (!out.root || st.onset_s < out.onset_s)) {
      out.root = c;
      out.onset_s = st.onset_s;
    }
  }
  return out;
}

bool mayday_region_owns(Controller c, const std::string& name) {
  auto starts = [&name](const char* p) { return name.rfind(p, 0) == 0; };
  switch (c) {
    case Controller::kPosition: return starts("PSC_POS") || starts("WPNAV_") || starts("WP_YAW");
    case Controller::kVelocity: return starts("PSC_VEL") || starts("PSC_ACC");
    case Controller::kAttitude:
      return starts("ATC_ANG_") || starts("ATC_ACCEL_R") || starts("ATC_ACCEL_P") || starts("ATC_ACCEL_Y") ||
             starts("ATC_INPUT") || name == "ANGLE_MAX";
    case Controller::kRate: return starts("ATC_RAT_");
    case Controller::kNavigation: return starts("NAVL1_") || name == "WP_RADIUS" || name == "WP_OVERSHOOT";
    case Controller::kSpeed:
      return starts("ATC_SPEED_") || name == "ATC_ACCEL_MAX" || name == "WP_SPEED" ||
             starts("CRUISE_");
    case Controller::kSteering: return starts("ATC_STR_");
  }
  return false;
}

}  // namespace rvp::forensics
