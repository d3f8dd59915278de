// FlightEvent: one discrete event of a simulated flight, for the events.csv ground truth: either a
// scheduled scenario event (with its index, whether it was applied, and whether it is malicious)
// or an event the autopilot emitted (parameter set, mode change, mission item, arming), tagged
// malicious when a malicious scenario event caused it. Host only.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/control/event.hpp"

namespace rvp::fieldsim {

struct FlightEvent {
  uint64_t t_us = 0;
  std::string source;   // "scenario" | "autopilot"
  int scenario_id = -1; // index into Scenario.event (scenario events and the events they caused)
  std::string kind;     // param_set, mode, arm, gradual_spoof, short_spoof, external_force, gust,
                        // mission_item, mission_current
  std::string name;     // parameter / mode / sensor name
  double value = 0.0;
  double old_value = 0.0;
  std::string detail;   // free text (no commas)
  bool malicious = false;
  std::string attack;   // AttackKind name, "" when legitimate
  bool applied = true;  // false: disabled by --disable-event or rejected by the autopilot
  std::string note;
};

// Collects what the autopilot emits; the runner tags each with the scenario event being applied.
class AutopilotEventLog final : public rvp::core::EventSink {
 public:
  void on_event(const rvp::core::Event& e) noexcept override;
  // Context set by the runner while it applies scenario event `id` (-1 none).
  void set_cause(int id, bool malicious, const std::string& attack) {
    cause_id_ = id;
    cause_malicious_ = malicious;
    cause_attack_ = attack;
  }
  std::vector<FlightEvent>& events() { return events_; }

 private:
  std::vector<FlightEvent> events_;
  int cause_id_ = -1;
  bool cause_malicious_ = false;
  std::string cause_attack_;
};

}  // namespace rvp::fieldsim
