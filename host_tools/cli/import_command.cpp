// rvplayer import: another autopilot's own log -> our on-board log (host_tools/importers), so that
// `rvplayer log`, `replay` and `diagnose` work on flights RVPlayer did not log itself.
// One subcommand per log format (`rvplayer import FORMAT FILE --model MODEL --out DIR [--rover]
// [--ignore-log-vehicle]`, the same options for every format): a row of kFormats.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "host_tools/cli/command.hpp"
#include "host_tools/cli/import_px4.hpp"
#include "host_tools/cli/import_vehicle_check.hpp"
#include "host_tools/importers/ardupilot_import.hpp"
#include "host_tools/logfile/model_file.hpp"

namespace rvp::cli {
namespace {

namespace imp = rvp::importers;

void ardupilot_help(std::ostream& out) {
  out << "usage: rvplayer import ardupilot FILE.bin --model MODEL --out DIR [--rover] [--ignore-log-vehicle]\n\n"
         "Imports an ArduPilot DataFlash log (.bin, as ArduCopter / ArduRover write it to the SD card)\n"
         "and writes DIR/onboard.rvlog, the log our own vehicle would have written of that flight (the\n"
         "on-board logger run over it with MODEL, `rvplayer sysid` output), and DIR/import_report.txt.\n\n"
         "What is taken from which message (instance 0 of each sensor, EKF core 0, time TimeUS):\n"
         "  control-loop ticks  every 2.5 ms (quad) / 20 ms (rover) over the IMU samples; each tick\n"
         "                      holds the latest IMU sample (a warning gives the IMU's logged rate)\n"
         "  IMU        GyrX/Y/Z AccX/Y/Z      -> gyro, accelerometer\n"
         "  GPS, GPA   Lat/Lng/Alt Spd/GCrs/VZ NSats Status, HAcc -> GPS (NED from the EKF origin ORGN,\n"
         "                      else from the first 3D fix)\n"
         "  BARO Alt, MAG MagX/Y/Z (mGauss), RFND Dist/Stat (old: Dist1) -> barometer, compass, rangefinder\n"
         "  XKF1 / NKF1  PN/PE/PD VN/VE/VD    -> the state estimate (else POS + GPS velocity)\n"
         "  ATT        Roll/Pitch/Yaw         -> the estimate's attitude; body rates = the gyro\n"
         "  RCOU       C1..C4 quad motors with MOT_PWM_MIN/MAX (unset or invalid: the throttle RC\n"
         "                      channel's RCn_MIN/MAX, n = RCMAP_THROTTLE, as ArduCopter does); rover\n"
         "                      C3 throttle, C1 steering with SERVOn_MIN/TRIM/MAX/REVERSED (all from\n"
         "                      the log's PARM)\n"
         "  PARM       the boot dump: values other than our defaults are set at the first tick (the\n"
         "                      vehicle's own tuning); later PARM: parameter-set events at their time\n"
         "                      (names our autopilot lacks are listed in the report, not dropped)\n"
         "  MODE       mode changes (ArduPilot's mode numbers are ours; modes we lack are warnings)\n"
         "  EV 10/11, ARM  arming;  CMD / MISE  mission items uploaded / started (item 0 = home)\n"
         "  MSG / VER  the firmware string: ArduRover means a rover (--rover forces it). An import as\n"
         "                      another vehicle than the firmware names (--rover on an ArduCopter log;\n"
         "                      an ArduPlane, ArduSub, Blimp log) is refused, exit 1, naming both;\n"
         "                      --ignore-log-vehicle imports it anyway (warned in the report)\n"
         "Not mapped, counted in the report: every other message (RCIN, CTUN, PIDx, BAT, XKF2..,\n"
         "other IMU/GPS instances, ...), other EV ids. The report lists the boot dump's names our\n"
         "autopilot lacks and how many values were set at the first tick.\n"
         "A damaged file (torn end, garbage between messages, unknown types) is read around the damage;\n"
         "the report says how much was skipped and where. A TimeUS off its stream's timeline (a jump\n"
         "of more than 20 of the stream's intervals, at least 0.5 s, that the stream comes back from;\n"
         "or a lone sample that far before, after or between the rest) is a damaged time: that sample\n"
         "is dropped and counted; a logging pause or a late start, which the stream goes on from, is\n"
         "kept. Events more than 60 s outside the IMU samples are dropped as damaged too. A log whose\n"
         "IMU samples still span more than 6 h (what a replay covers) is refused, saying so.\n\n"
         "exit status: 0 imported, 1 the file is not a usable DataFlash log, it says it is another\n"
         "vehicle than the import's, or MODEL/DIR fails (the message names file, offset and what was\n"
         "expected), 2 usage error\n\n"
         "example:\n"
         "  rvplayer import ardupilot 00000042.BIN --model out/sysid/quad.model --out out/imp42\n"
         "  rvplayer log stats out/imp42/onboard.rvlog\n";
}

void import_help(std::ostream& out) {
  out << "usage: rvplayer import FORMAT FILE --model MODEL --out DIR [--rover] [--ignore-log-vehicle]\n\n"
         "Imports another autopilot's own flight log into RVPlayer's on-board log format.\n"
         "formats:\n"
         "  ardupilot  ArduPilot DataFlash .bin (ArduCopter, ArduRover)\n"
         "  px4        PX4 ULog .ulg (multicopter; --rover for a rover)\n"
         "`rvplayer import FORMAT --help` says what is taken from which message.\n"
         "options (every format):\n"
         "  --rover               import as a rover (50 Hz ticks, throttle and steering)\n"
         "  --ignore-log-vehicle  import even though the log says it is another vehicle than the\n"
         "                        import's (otherwise exit 1, naming what the log says and what was asked)\n\n";
  ardupilot_help(out);
  out << "\n";
  import_px4_help(out);
}

struct Args {
  std::string file, model, out;
  bool rover = false;
  bool ignore_log_vehicle = false;  // import even where the log says it is another vehicle
  bool help = false;
};

Args parse_args(const std::vector<std::string>& args) {
  Args a;
  for (size_t i = 1; i < args.size(); ++i) {
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{args[i] + " needs a value"};
      return args[++i];
    };
    const std::string& o = args[i];
    if (o == "--help" || o == "-h") a.help = true;
    else if (o == "--model") a.model = value();
    else if (o == "--out") a.out = value();
    else if (o == "--rover") a.rover = true;
    else if (o == kIgnoreLogVehicleFlag) a.ignore_log_vehicle = true;
    else if (!o.empty() && o[0] == '-') throw UsageError{"unknown option '" + o + "' for import " + args[0]};
    else if (a.file.empty()) a.file = o;
    else throw UsageError{"one log file only, got '" + a.file + "' and '" + o + "'"};
  }
  if (a.help) return a;
  if (a.file.empty()) throw UsageError{"missing FILE (the " + args[0] + " log)"};
  if (a.model.empty()) throw UsageError{"missing --model MODEL"};
  if (a.out.empty()) throw UsageError{"missing --out DIR"};
  return a;
}

std::string summary(const imp::ArdupilotImport& r) {
  std::map<rvp::core::EventKind, int> n;
  for (const auto& e : r.flight.events) ++n[e.kind];
  const auto& t = r.flight.ticks;
  // %.0f, not a cast to int: a span is 64-bit microseconds (the import refuses one over 6 h, but
  // the text must not overflow whatever it is given).
  char span[32];
  std::snprintf(span, sizeof span, "%.0f", static_cast<double>(t.back().frame.t_us - t.front().frame.t_us) * 1e-6);
  using K = rvp::core::EventKind;
  return std::string(r.flight.vehicle == imp::ImportedVehicle::kRover ? "rover" : "quad") + ", " +
         std::to_string(t.size()) + " ticks (" + span + " s at " +
         std::to_string(static_cast<int>(r.flight.loop_rate_hz)) + " Hz), " + std::to_string(r.flight.events.size()) +
         " events (" + std::to_string(n[K::kParamSet]) + " parameter sets, " + std::to_string(n[K::kModeChange]) +
         " mode changes, " + std::to_string(n[K::kArm]) + " arming, " +
         std::to_string(n[K::kMissionItem] + n[K::kMissionCurrent]) + " mission), " +
         std::to_string(r.flight.unmapped_params.size()) + " unmapped parameter sets, " +
         std::to_string(r.flight.warnings.size()) + " warnings";
}

int run_ardupilot(const Args& a) {
  const std::string me = "rvplayer import ardupilot: ";
  rvp::core::LoggerModel model;
  imp::ArdupilotImport r;
  try {
    model = rvp::logfile::load_model_file(a.model);
    imp::ArdupilotImportOptions opt;
    opt.rover = a.rover;
    r = imp::import_ardupilot_file(a.file, opt);
  } catch (const std::exception& e) {
    std::cerr << me << e.what() << "\nnothing written\n";
    return kExitFailure;
  }
  const std::string refused = import_vehicle_refusal(a.file, a.model, model, r.logged_vehicle, r.flight.vehicle, a.rover,
                                                     a.ignore_log_vehicle);
  if (!refused.empty()) {
    std::cerr << me << refused << "\nnothing written\n";
    return kExitFailure;
  }
  const std::string ignored = ignored_log_vehicle_warning(r.logged_vehicle, r.flight.vehicle);
  if (!ignored.empty()) r.flight.warnings.insert(r.flight.warnings.begin(), ignored);
  try {
    std::filesystem::create_directories(a.out);
    imp::write_onboard_log(r.flight, model, a.out + "/onboard.rvlog");
    std::ofstream rep(a.out + "/import_report.txt");
    rep << imp::ardupilot_import_report(r);
    if (!rep) throw std::runtime_error(a.out + "/import_report.txt: cannot write");
  } catch (const std::exception& e) {
    std::cerr << me << e.what() << "\n";
    return kExitFailure;
  }
  std::cout << "imported " << a.file << ": " << summary(r) << "\n";
  for (size_t i = 0; i < r.flight.warnings.size() && i < 5; ++i) std::cout << "  warning: " << r.flight.warnings[i] << "\n";
  if (r.flight.warnings.size() > 5) std::cout << "  ... " << r.flight.warnings.size() - 5 << " more in the report\n";
  std::cout << "wrote " << a.out << "/onboard.rvlog and " << a.out << "/import_report.txt\n";
  return kExitOk;
}

int run_px4(const Args& a) { return import_px4_run(a.file, a.model, a.out, a.rover, a.ignore_log_vehicle); }

struct Format {
  const char* name;
  void (*help)(std::ostream& out);
  int (*run)(const Args& a);
};

const Format kFormats[] = {
    {"ardupilot", ardupilot_help, run_ardupilot},
    {"px4", import_px4_help, run_px4},
};

int import_run(const std::vector<std::string>& args) {
  try {
    std::string names;
    for (const Format& f : kFormats) names += std::string(names.empty() ? "" : ", ") + f.name;
    if (args.empty()) throw UsageError{"missing FORMAT (" + names + ")"};
    if (args[0] == "--help" || args[0] == "-h") {
      import_help(std::cout);
      return kExitOk;
    }
    for (const Format& f : kFormats) {
      if (args[0] != f.name) continue;
      const Args a = parse_args(args);
      if (!a.help) return f.run(a);
      f.help(std::cout);
      return kExitOk;
    }
    throw UsageError{"unknown format '" + args[0] + "' (" + names + ")"};
  } catch (const UsageError& e) {
    std::cerr << "rvplayer import: " << e.message << "\ntry 'rvplayer import --help'\n";
    return kExitUsage;
  }
}

}  // namespace

const Command& import_command() {
  static const Command c{"import", "import another autopilot's log (ArduPilot .bin, PX4 .ulg) as an onboard.rvlog",
                         import_help, import_run};
  return c;
}

}  // namespace rvp::cli
