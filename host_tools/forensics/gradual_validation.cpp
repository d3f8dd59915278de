#include "host_tools/forensics/gradual_validation.hpp"

#include <algorithm>

namespace rvp::forensics {

ValidationResult validate_sensors(const StateComputationGraph& g, const SensorCheckFn& check) {
  ValidationResult r;
  std::vector<ScgSensor> decided;
  std::vector<ScgSensor> unusable;  // no comparable reference with the current verified set
  for (;;) {
    bool progressed = false;
    for (ScgSensor s : g.sensors) {  // SCG order: the first verifiable sensor goes next
      if (std::find(decided.begin(), decided.end(), s) != decided.end()) continue;
      if (std::find(unusable.begin(), unusable.end(), s) != unusable.end()) continue;
      std::vector<ScgReference> refs = references_for(g, s, r.verified);
      if (refs.empty()) continue;
      ValidationStep step{s, refs, check(s, refs)};
      r.replays += step.check.replays;
      if (!step.check.usable) {
        unusable.push_back(s);
        continue;
      }
      if (step.check.consistent) unusable.clear();  // new references: retry the others
      (step.check.consistent ? r.verified : r.spoofed).push_back(s);
      decided.push_back(s);
      r.path += sensor_letter(s);
      r.steps.push_back(std::move(step));
      progressed = true;
      break;
    }
    if (!progressed) break;
  }
  for (ScgSensor s : g.sensors) {
    if (std::find(decided.begin(), decided.end(), s) == decided.end()) r.unverifiable.push_back(s);
  }
  return r;
}

}  // namespace rvp::forensics
