// Flight report files: events.csv (every discrete event, with the malicious ground truth) and
// accident.json (the genuine accident state, or "no accident", plus a flight summary), and the
// one-line outcome `rvplayer fly` prints. Formats: SPEC.md. Host only; throws std::runtime_error
// on I/O errors.
#pragma once
#include <string>

#include "host_tools/fieldsim/flight_runner.hpp"

namespace rvp::fieldsim {

void write_events_csv(const FlightResult& r, const std::string& path);
void write_accident_json(const FlightResult& r, const std::string& path);
std::string outcome_line(const FlightResult& r);

}  // namespace rvp::fieldsim
