// The vehicle checks every `rvplayer import FORMAT` makes before it writes anything: the log's
// own word on its vehicle (host_tools/importers/logged_vehicle.hpp) against the vehicle it is
// imported as, then MODEL's vehicle against that. Host only.
#pragma once
#include <string>

#include "core/logger/logger_model.hpp"
#include "host_tools/importers/logged_vehicle.hpp"

namespace rvp::cli {

inline constexpr const char* kIgnoreLogVehicleFlag = "--ignore-log-vehicle";

// "" if the import may go on, else why not (for stderr, after "rvplayer import FORMAT: ").
// rover_flag: --rover was given; ignore_logged: --ignore-log-vehicle was.
inline std::string import_vehicle_refusal(const std::string& file, const std::string& model_path,
                                          const rvp::core::LoggerModel& model,
                                          const rvp::importers::LoggedVehicle& logged,
                                          rvp::importers::ImportedVehicle as, bool rover_flag, bool ignore_logged) {
  namespace imp = rvp::importers;
  const std::string against = imp::logged_vehicle_conflict(logged, as);
  if (!against.empty() && !ignore_logged) {
    return file + ": " + against + (rover_flag ? " as --rover asks" : " as it is imported without --rover") + "; " +
           kIgnoreLogVehicleFlag + " imports it anyway";
  }
  const bool model_rover = model.vehicle == rvp::core::pb::VehicleType::kRover;
  if (model_rover == (as == imp::ImportedVehicle::kRover)) return "";
  std::string why = model_path + " is a model for a " + (model_rover ? "rover" : "quad") + ", the import is a " +
                    imp::imported_vehicle_text(as);
  if (logged.kind != imp::LoggedKind::kUnknown && against.empty()) {
    why += " (as the log says: " + logged.source + ")";
  } else {
    why += rover_flag ? " (--rover)" : " (--rover imports a rover)";
  }
  return why;
}

// The warning an import overridden with --ignore-log-vehicle carries into its report.
inline std::string ignored_log_vehicle_warning(const rvp::importers::LoggedVehicle& logged,
                                               rvp::importers::ImportedVehicle as) {
  const std::string against = rvp::importers::logged_vehicle_conflict(logged, as);
  return against.empty() ? "" : std::string(kIgnoreLogVehicleFlag) + ": imported although " + against;
}

}  // namespace rvp::cli
