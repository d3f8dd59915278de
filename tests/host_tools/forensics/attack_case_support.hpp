// Shared by the attack-suite end-to-end tests: a suite case flown with the on-board logger (the
// field simulator + a model identified by sysid from profile flights) and the checks every
// tampering / defective-check verdict must pass against the scenario's own ground truth.
#pragma once
#include <string>
#include <vector>

#include "host_tools/forensics/diagnosis.hpp"
#include "host_tools/replay/recorded_flight.hpp"
#include "scenario.pb.h"

namespace rvp::forensics::test {

// The vehicle's model, identified from the shared profile flights (prefix "profile_quad" or
// "profile_rover").
rvp::core::LoggerModel identified_model(rvp::proto::VehicleType vehicle, const std::string& prefix);

// scenarios/attacks/<name>.txtpb, shortened to duration_s.
rvp::proto::Scenario attack_case(const std::string& name, double duration_s);

// The scenario's malicious parameter updates (names, in file order); tampered_param: the last.
std::vector<std::string> malicious_params(const rvp::proto::Scenario& sc);
std::string tampered_param(const rvp::proto::Scenario& sc);

// A tampering / defective-check case of the suite flown with the on-board logger: the flight
// must have its accident and the scenario must mark a parameter update malicious.
void fly_tampering_case(const std::string& name, double duration_s, rvp::proto::VehicleType vehicle,
                        rvp::replay::RecordedFlight* flight, std::string* tampered);

// One of the minimal fixes is the tampered parameter: either its update is disabled or, for a
// safety-check threshold, the threshold itself is changed back. (Another single-threshold fix may
// exist too, e.g. enabling a disabled check; the verdict lists the alternatives.) No minimal fix
// disables an event the scenario did not mark malicious.
void expect_root_cause_is(const Diagnosis& d, const std::string& tampered);
// The same with several malicious updates: every minimal fix changes only malicious ones, and
// at least one names one of them.
void expect_root_cause_among(const Diagnosis& d, const std::vector<std::string>& malicious);

}  // namespace rvp::forensics::test
