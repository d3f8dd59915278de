// Px4ParamMap: the PX4 parameters that have a counterpart in our ParamTable (ArduPilot names),
// with the unit conversion. Only concepts that exist in both autopilots are mapped; e.g. PX4's
// rate-loop gains and ArduCopter's ATC_RAT_* both turn a rate error in rad/s into a normalised
// torque, so they map 1:1, while PX4's MPC_Z_VEL_I_ACC has no ArduPilot slot (ArduCopter closes
// the vertical loop on acceleration, PSC_ACCZ_*) and stays unmapped. Every parameter not in the
// table goes to ImportedFlight::unmapped_params. Host only.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "host_tools/importers/imported_flight.hpp"

namespace rvp::importers {

struct Px4ParamRow {
  const char* px4;
  const char* ardupilot;
  double scale;   // ardupilot value = px4 value * scale
  bool copter;    // row applies to the quad import
  bool rover;     // row applies to the rover import
  const char* why;  // the units, for --help and the import report
};

struct MappedParam {
  std::string name;  // ArduPilot name (a ParamTable row of the vehicle)
  double value;      // in ArduPilot units
};

// Every row, in table order.
const std::vector<Px4ParamRow>& px4_param_rows();

// The ArduPilot name and value of a PX4 parameter for `vehicle`, or nullopt (unmapped).
std::optional<MappedParam> map_px4_param(const std::string& px4_name, double px4_value, ImportedVehicle vehicle);

}  // namespace rvp::importers
