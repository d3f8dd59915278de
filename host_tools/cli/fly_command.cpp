// rvplayer fly: fly a scenario in the field simulator and write its ground truth.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <unistd.h>

#include "core/build_info.hpp"
#include "core/hil/hil_config.hpp"
#include "host_tools/cli/command.hpp"
#include "host_tools/fieldsim/flight_recorder.hpp"
#include "host_tools/fieldsim/flight_report.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/logfile/model_file.hpp"
#include "host_tools/logfile/onboard_log_sink.hpp"

namespace rvp::cli {
namespace {

void fly_help(std::ostream& out) {
  out << "usage: rvplayer fly SCENARIO --out DIR [--seed N] [--disable-event N]... [--disable-gust N]...\n"
         "                  [--profile-trace] [--model FILE] [--quiet]\n\n"
         "Flies SCENARIO (protobuf text, proto/scenario.proto; examples in scenarios/) in the field\n"
         "simulator: the truth plant, wind, obstacles, sensors and attacks of the scenario, around the\n"
         "reference autopilot (core/control). Writes into DIR (created if needed):\n"
         "  truth.csv      full-rate ground truth: t, pos, vel, euler, rates, motor commands, wind, ...\n"
         "  events.csv     every discrete event (scenario and autopilot), with the malicious ground truth\n"
         "  accident.json  the genuine accident (kind, time, position) or \"accident\": false\n"
         "  sensors.bin    the sensor frames the autopilot read, for hardware-in-the-loop playback\n"
         "  onboard.rvlog  with --model: the on-board log, written by the vehicle's own logger\n"
         "                 (core/logger AdaptiveLogger -> LogWriter -> LogStore; `rvplayer log dump`)\n"
         "  hil_inputs.bin with --model: commands + log configuration for hardware-in-the-loop playback\n"
         "                 (hil_firmware_m4 / hil_firmware_linux rewrite onboard.rvlog from it)\n"
         "and prints a one-line outcome. The same scenario and seed give byte-identical files.\n\n"
         "options:\n"
         "  --out DIR            output directory (required)\n"
         "  --seed N             override the scenario's seed (wind, gusts, noise all follow it)\n"
         "  --disable-event N    skip scenario event N (index in the file's `event` list, also the\n"
         "                       scenario_id column of events.csv); repeatable. Disturbances stay the\n"
         "                       same: this is the what-if re-flight.\n"
         "  --disable-gust N     remove environment gust N; repeatable\n"
         "  --model FILE         identified model (`rvplayer sysid`, model.proto) for the on-board\n"
         "                       adaptive logger; writes onboard.rvlog\n"
         "  --profile-trace      also write profile.csv: the autopilot's state estimate, IMU and motor\n"
         "                       commands at full rate, what a vehicle records on a profile flight;\n"
         "                       the input of `rvplayer sysid` (format: fieldsim/SPEC.md)\n"
         "  --quiet              no progress, only the outcome line\n\n"
         "exit status: 0 flown (with or without accident), 1 bad scenario or I/O error, 2 usage error\n\n"
         "examples:\n"
         "  rvplayer fly scenarios/motivating_example.txtpb --out out/mot\n"
         "  rvplayer fly scenarios/motivating_example.txtpb --out out/mot_whatif --disable-event 1\n";
}

int fly_run(const std::vector<std::string>& args) {
  std::string scenario_path;
  std::string out_dir;
  bool quiet = false;
  std::string model_path;
  rvp::fieldsim::FlyOptions opt;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--out") out_dir = value();
    else if (a == "--seed") opt.seed = parse_u64(a, value());
    else if (a == "--disable-event") opt.disabled_events.insert(parse_int(a, value()));
    else if (a == "--disable-gust") opt.disabled_gusts.insert(parse_int(a, value()));
    else if (a == "--quiet") quiet = true;
    else if (a == "--profile-trace") opt.profile_trace = true;
    else if (a == "--model") model_path = value();
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option '" + a + "'"};
    else if (scenario_path.empty()) scenario_path = a;
    else throw UsageError{"only one SCENARIO, got a second: '" + a + "'"};
  }
  if (scenario_path.empty()) throw UsageError{"missing SCENARIO (a .txtpb file)"};
  if (out_dir.empty()) throw UsageError{"missing --out DIR"};

  rvp::proto::Scenario sc;
  try {
    sc = rvp::fieldsim::load_scenario_file(scenario_path);
  } catch (const rvp::fieldsim::ScenarioError& e) {
    std::cerr << "rvplayer fly: " << e.what() << "\nnothing written\n";
    return kExitFailure;
  }
  for (int id : opt.disabled_events) {
    if (id >= sc.event_size()) {
      throw UsageError{"--disable-event " + std::to_string(id) + ": the scenario has " +
                       (sc.event_size() == 0 ? std::string("no events")
                                             : std::to_string(sc.event_size()) + " events (0.." +
                                                   std::to_string(sc.event_size() - 1) + ")")};
    }
  }
  for (int id : opt.disabled_gusts) {
    if (id >= sc.environment().gust_size()) {
      throw UsageError{"--disable-gust " + std::to_string(id) + ": the scenario has " +
                       std::to_string(sc.environment().gust_size()) + " gusts"};
    }
  }
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (!quiet && sc.duration_s() >= 30.0) {
    opt.progress = [tty](double fraction, double t_s) {
      const int pct = static_cast<int>(fraction * 100.0);
      if (tty) {
        std::fprintf(stderr, "\rflying: %3d%%  t = %.1f s", pct, t_s);
      } else if (pct % 10 == 0) {
        std::fprintf(stderr, "flying: %d%% t = %.1f s\n", pct, t_s);
      }
    };
  }
  std::unique_ptr<rvp::logfile::OnboardLogSink> onboard;
  rvp::core::hil::HilConfig hil_cfg;
  if (!model_path.empty()) {
    rvp::core::LoggerModel model;
    try {
      model = rvp::logfile::load_model_file(model_path);
    } catch (const rvp::logfile::ModelFileError& e) {
      std::cerr << "rvplayer fly: " << e.what() << "\nnothing written\n";
      return kExitFailure;
    }
    if ((model.vehicle == rvp::core::pb::VehicleType::kQuad) != (sc.vehicle() == rvp::proto::VEHICLE_QUAD)) {
      const bool model_quad = model.vehicle == rvp::core::pb::VehicleType::kQuad;
      std::cerr << "rvplayer fly: " << model_path << " is a " << (model_quad ? "quad" : "rover") << " model, the scenario flies a "
                << (model_quad ? "rover" : "quad") << "\nnothing written\n";
      return kExitFailure;
    }
    // One configuration for the on-board log here and for its HIL playback on the firmware
    // images (hil_inputs.bin), Boot firmware_build included, so all of them write the same bytes.
    hil_cfg.model = model;
    hil_cfg.logger.loop_rate_hz = sc.vehicle() == rvp::proto::VEHICLE_QUAD ? 400u : 50u;
    hil_cfg.medium.sectors = rvp::logfile::OnboardLogSink::sectors_for_flight(sc.duration_s(), hil_cfg.logger.loop_rate_hz);
    std::snprintf(hil_cfg.firmware_build, sizeof hil_cfg.firmware_build, "%s", rvp::core::firmware_build());
    onboard = std::make_unique<rvp::logfile::OnboardLogSink>(hil_cfg);
    opt.tap = onboard.get();
    opt.hil_config = &hil_cfg;
  }
  const rvp::fieldsim::FlightResult r = rvp::fieldsim::fly_to_directory(sc, opt, out_dir);
  if (onboard) {
    onboard->finish();
    onboard->write_file(out_dir + "/onboard.rvlog");
  }
  if (opt.progress && tty) std::fprintf(stderr, "\r%40s\r", "");
  std::cout << rvp::fieldsim::outcome_line(r) << "\n";
  return kExitOk;
}

}  // namespace

const Command& fly_command() {
  static const Command c{"fly", "fly a scenario in the field simulator; write truth, events, accident",
                         fly_help, fly_run};
  return c;
}

}  // namespace rvp::cli
