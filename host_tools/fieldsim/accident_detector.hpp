// AccidentDetector: decides, tick by tick, whether the accident the scenario defines has happened
// (proto AccidentDefinition): a truth-plant crash, a horizontal deviation from the planned path
// beyond max_deviation_m (checked while the mission is being flown), roll/pitch oscillation with
// peak-to-peak beyond oscillation_deg inside oscillation_window_s, or a rover pushing against an
// obstacle for longer than collision_contact_s. The first criterion to hold is latched. Host only.
//
// Complexity O(window samples) per tick at most (oscillation, decimated to 50 Hz); allocates at
// construction only.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "host_tools/fieldsim/crash_state.hpp"
#include "host_tools/fieldsim/planned_path.hpp"
#include "host_tools/fieldsim/truth_state.hpp"
#include "scenario.pb.h"

namespace rvp::fieldsim {

struct Accident {
  bool happened = false;
  std::string kind;    // "crash:impact", "crash:tip_over", "crash:obstacle", "deviation",
                       // "oscillation", "collision"
  double t_s = 0.0;
  Eigen::Vector3d pos_ned_m = Eigen::Vector3d::Zero();
  double speed_mps = 0.0;
  int obstacle = -1;
  double value = 0.0;  // the measured quantity (deviation m, peak-to-peak deg, contact s)
};

struct AccidentInputs {
  double t_s = 0.0;
  const TruthState* truth = nullptr;
  const CrashState* crash = nullptr;
  bool on_mission = false;       // armed and flying the mission (deviation is checked then)
  int contact_obstacle = -1;     // rover: obstacle being pushed, -1 none
  double contact_s = 0.0;
};

class AccidentDetector {
 public:
  AccidentDetector(const rvp::proto::AccidentDefinition& def, const PlannedPath& path,
                   double tick_rate_hz);

  // Returns true when the accident happened at this tick (or before).
  bool update(const AccidentInputs& in);
  const Accident& accident() const { return acc_; }

 private:
  void latch(const std::string& kind, const AccidentInputs& in, double value);

  rvp::proto::AccidentDefinition def_;
  const PlannedPath& path_;
  Accident acc_;
  int decim_ = 1;
  int decim_count_ = 0;
  std::vector<Eigen::Vector2d> window_;  // roll, pitch in degrees, ring
  size_t window_next_ = 0;
  size_t window_fill_ = 0;
};

}  // namespace rvp::fieldsim
