// rvplayer import px4 (see import_px4.hpp).
#include "host_tools/cli/import_px4.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "host_tools/cli/command.hpp"
#include "host_tools/cli/import_vehicle_check.hpp"
#include "host_tools/importers/px4_import.hpp"
#include "host_tools/importers/px4_import_report.hpp"
#include "host_tools/importers/px4_param_map.hpp"
#include "host_tools/importers/ulog_reader.hpp"
#include "host_tools/logfile/model_file.hpp"

namespace rvp::cli {
namespace {

namespace imp = rvp::importers;

std::string summary(const imp::UlogFile& log, const imp::ImportedFlight& f) {
  std::map<rvp::core::EventKind, int> n;
  for (const auto& e : f.events) ++n[e.kind];
  using K = rvp::core::EventKind;
  // %.0f, not a cast to int (it overflowed on a span of damaged timestamps): 64-bit microseconds.
  char span[32];
  std::snprintf(span, sizeof span, "%.0f",
                static_cast<double>(f.ticks.back().frame.t_us - f.ticks.front().frame.t_us) * 1e-6);
  return std::string(f.vehicle == imp::ImportedVehicle::kRover ? "rover" : "quad") + ", " +
         std::to_string(log.topics.size()) + " topics, " + std::to_string(f.ticks.size()) + " ticks (" +
         span + " s at " + std::to_string(static_cast<int>(f.loop_rate_hz)) +
         " Hz), " + std::to_string(f.events.size()) + " events (" + std::to_string(n[K::kParamSet]) +
         " parameter sets, " + std::to_string(n[K::kModeChange]) + " mode changes, " + std::to_string(n[K::kArm]) +
         " arming, " + std::to_string(n[K::kMissionItem] + n[K::kMissionCurrent]) + " mission), " +
         std::to_string(f.unmapped_params.size()) + " unmapped parameter values, " + std::to_string(f.warnings.size()) +
         " warnings";
}

}  // namespace

void import_px4_help(std::ostream& out) {
  out << "usage: rvplayer import px4 FILE.ulg --model MODEL --out DIR [--rover] [--ignore-log-vehicle]\n\n"
         "Imports a PX4 ULog (.ulg, as PX4's logger writes it to the SD card) and writes\n"
         "DIR/onboard.rvlog, the log our own vehicle would have written of that flight (the on-board\n"
         "logger run over it with MODEL, `rvplayer sysid` output), and DIR/import_report.txt.\n"
         "Quad unless --rover. What the log says its vehicle is must agree, else the import is refused\n"
         "(exit 1, naming what the log says and what was asked; --ignore-log-vehicle imports it anyway,\n"
         "warned in the report): vehicle_status is_vtol / vehicle_type / system_type (MAV_TYPE) as most\n"
         "samples hold them, else the MAV_TYPE parameter, else SYS_AUTOSTART's airframe group\n"
         "(4000-12999, 14000-14999, 24000-24999 multicopters; 50000-59999 rovers; not in a SITL log).\n\n"
         "What is taken from which topic (instance 0 of each; time = the topics' timestamps, us since\n"
         "PX4's boot):\n"
         "  control-loop ticks  every 2.5 ms (quad) / 20 ms (rover) over sensor_combined; each tick\n"
         "                      holds the latest sample (a warning gives the logged rate)\n"
         "  sensor_combined     gyro_rad[3], accelerometer_m_s2[3]   -> gyro, accelerometer\n"
         "  vehicle_gps_position, else sensor_gps   lat/lon/alt (or latitude_deg/longitude_deg/\n"
         "                      altitude_msl_m), vel_n/e/d_m_s, satellites_used, fix_type, eph -> GPS\n"
         "  vehicle_air_data    baro_alt_meter (zeroed where the estimate is) -> barometer\n"
         "  vehicle_magnetometer magnetometer_ga[3] -> compass;  distance_sensor current_distance\n"
         "                      (downward-facing only) -> rangefinder\n"
         "  vehicle_local_position x,y,z,vx,vy,vz (interpolated) + vehicle_attitude q[4] (ZYX Euler)\n"
         "                      -> the state estimate; body rates vehicle_angular_velocity, else the gyro\n"
         "  actuator_motors control[0..3] -> motors (PX4's quad-X order is ArduPilot's); else\n"
         "                      actuator_outputs output[0..3] PWM with PWM_MAIN_MIN/MAX (or 1000..2000,\n"
         "                      warned). Rover: actuator_motors[0] throttle, actuator_servos[0] steering\n"
         "  NED origin          vehicle_local_position ref_lat/ref_lon/ref_alt, else the first 3-D fix\n"
         "  parameters (P)      PX4 names with a counterpart of ours -> parameter sets (initial values\n"
         "                      that differ from our defaults at the first tick, changes at their time):\n";
  for (const imp::Px4ParamRow& r : imp::px4_param_rows()) {
    out << "                        " << r.px4 << " -> " << r.ardupilot << " (" << (r.copter ? "quad" : "rover") << ", "
        << r.why << ")\n";
  }
  out << "                      every other parameter is listed in the report, with value and time\n"
         "  vehicle_status      nav_state -> mode (MANUAL/STAB 0, ALTCTL 2, POSCTL and AUTO_LOITER 5\n"
         "                      LOITER, AUTO_MISSION 3, AUTO_RTL 6, OFFBOARD and AUTO_TAKEOFF 4 GUIDED,\n"
         "                      AUTO_LAND/DESCEND/PRECLAND 9; rover MANUAL 0, AUTO_LOITER 4 HOLD,\n"
         "                      AUTO_MISSION 10, AUTO_RTL 11, OFFBOARD 15); arming_state 2 -> armed\n"
         "  navigator_mission_item, mission_result  mission items as they became current (PX4 does not\n"
         "                      log the upload: only the items flown are known), current-item changes\n"
         "Not mapped, named in the report with their message counts: every other topic (estimator_*,\n"
         "battery_status, input_rc, vehicle_*_setpoint, ...), other instances, nav_states without a\n"
         "mode of ours (ACRO, ORBIT, FOLLOW_TARGET, TERMINATION), logged strings (listed).\n"
         "A damaged file (torn end, corrupt sizes, unknown message types) is read around the damage\n"
         "(resynchronising at sync messages); the report says what was skipped and where. A timestamp\n"
         "off its topic's timeline (a jump of more than 20 of the topic's intervals, at least 0.5 s,\n"
         "that the topic comes back from; or a lone sample that far before, after or between the rest)\n"
         "is a damaged time: that sample is dropped and counted; a logging pause or a late start,\n"
         "which the topic goes on from, is kept. Events more than 60 s outside sensor_combined are\n"
         "dropped as damaged too. A log whose sensor_combined still spans more than 6 h (what a\n"
         "replay covers) is refused, saying so.\n\n"
         "exit status: 0 imported, 1 the file is not a usable ULog, it says it is another vehicle than\n"
         "the import's, or MODEL/DIR fails (the message names the file, the byte offset and what was\n"
         "expected), 2 usage error\n\n"
         "example:\n"
         "  rvplayer import px4 log_12_2024-5-1-10-02-11.ulg --model out/sysid/quad.model --out out/px4_12\n"
         "  rvplayer log stats out/px4_12/onboard.rvlog\n";
}

int import_px4_run(const std::string& file, const std::string& model_path, const std::string& out_dir, bool rover,
                   bool ignore_log_vehicle) {
  const std::string me = "rvplayer import px4: ";
  rvp::core::LoggerModel model;
  imp::UlogFile log;
  imp::ImportedFlight f;
  try {
    model = rvp::logfile::load_model_file(model_path);
    imp::UlogReadOptions ropt;
    ropt.topics = imp::px4_imported_topics();
    log = imp::read_ulog(file, ropt);
    f = imp::import_px4(log, imp::Px4ImportOptions{rover ? imp::ImportedVehicle::kRover : imp::ImportedVehicle::kQuad});
  } catch (const std::exception& e) {
    std::cerr << me << e.what() << "\nnothing written\n";
    return kExitFailure;
  }
  const imp::LoggedVehicle logged = imp::px4_logged_vehicle(log);
  const std::string refused =
      import_vehicle_refusal(file, model_path, model, logged, f.vehicle, rover, ignore_log_vehicle);
  if (!refused.empty()) {
    std::cerr << me << refused << "\nnothing written\n";
    return kExitFailure;
  }
  const std::string ignored = ignored_log_vehicle_warning(logged, f.vehicle);
  if (!ignored.empty()) f.warnings.insert(f.warnings.begin(), ignored);
  try {
    std::filesystem::create_directories(out_dir);
    imp::write_onboard_log(f, model, out_dir + "/onboard.rvlog");
    std::ofstream rep(out_dir + "/import_report.txt");
    rep << imp::px4_import_report(log, f);
    if (!rep) throw std::runtime_error(out_dir + "/import_report.txt: cannot write");
  } catch (const std::exception& e) {
    std::cerr << me << e.what() << "\n";
    return kExitFailure;
  }
  std::cout << "imported " << file << ": " << summary(log, f) << "\n";
  for (size_t i = 0; i < f.warnings.size() && i < 5; ++i) std::cout << "  warning: " << f.warnings[i] << "\n";
  if (f.warnings.size() > 5) std::cout << "  ... " << f.warnings.size() - 5 << " more in the report\n";
  std::cout << "wrote " << out_dir << "/onboard.rvlog and " << out_dir << "/import_report.txt\n";
  return kExitOk;
}

}  // namespace rvp::cli
