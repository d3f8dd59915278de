// The ArduPilot importer's resampling: collected DataFlash streams -> ticks on our control-loop
// grid (the mapping is listed in ardupilot_import.hpp). Slow sensors are fresh on the first tick
// at or after their sample; two samples within one tick keep the later one (counted). The
// estimate holds its first sample before it begins; the outputs are zero before the first RCOU
// (nothing is known of them, and zero is what a disarmed vehicle outputs).
#pragma once
#include <string>
#include <vector>

#include "host_tools/importers/ardupilot_local_frame.hpp"
#include "host_tools/importers/ardupilot_streams.hpp"
#include "host_tools/importers/imported_flight.hpp"

namespace rvp::importers {

// RCOU PWM -> our ActuatorCommand. Quad: motors (pwm - min) / (max - min), 0..1. Rover: channel
// (pwm - trim) / (max - trim) above trim, / (trim - min) below, -1..1, negated when reversed.
struct PwmChannel {
  float min_us = 1100.0f, trim_us = 1500.0f, max_us = 1900.0f;
  bool reversed = false;
  float bidirectional(float pwm_us) const;
};

struct PwmScaling {
  float mot_min_us = 1000.0f, mot_max_us = 2000.0f;  // quad
  PwmChannel steering, throttle;                     // rover: RCOU C1, C3
  float motor(float pwm_us) const;
};

struct TickBuildStats {
  uint64_t imu_interval_median_us = 0;
  uint64_t coalesced_samples = 0;  // slow-sensor samples replaced by a later one in the same tick
};

std::vector<ImportedTick> build_ardupilot_ticks(const ArdupilotStreams& s, ImportedVehicle vehicle,
                                                const LocalFrame& origin, const PwmScaling& pwm,
                                                TickBuildStats* stats, std::vector<std::string>* warnings);

}  // namespace rvp::importers
