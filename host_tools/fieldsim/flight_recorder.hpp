// fly_to_directory: flies a scenario and writes its output directory (truth.csv, events.csv,
// accident.json, sensors.bin; formats in SPEC.md). The directory is created if needed; files are
// written to "<name>.partial" and renamed when complete, so a failed run leaves no file that looks
// finished. Host only; throws std::runtime_error on I/O errors.
#pragma once
#include <string>

#include "host_tools/fieldsim/flight_runner.hpp"

namespace rvp::fieldsim {

FlightResult fly_to_directory(const rvp::proto::Scenario& scenario, const FlyOptions& options,
                              const std::string& out_dir);

}  // namespace rvp::fieldsim
