// rvplayer replay: replay a mission from an on-board log under a what-if policy.
#include <iostream>
#include <stdexcept>
#include <string>

#include "host_tools/cli/command.hpp"
#include "host_tools/cli/log_input_loading.hpp"
#include "host_tools/forensics/diagnosis.hpp"
#include "host_tools/replay/log_replay_input.hpp"
#include "host_tools/replay/replay_output.hpp"
#include "host_tools/replay/replayer.hpp"

namespace rvp::cli {
namespace {

void replay_help(std::ostream& out) {
  out << "usage: rvplayer replay LOG --model FILE --out DIR [--scenario FILE] [--accident FILE] [--boot ID]\n"
         "                     [--disable-event N]... [--no-disturbance] [--sensor NAME=SRC,...]\n"
         "                     [--set-threshold NAME=VALUE]... [--sync-every K | --no-sync]\n"
         "                     [--sync-source recorded|correction]\n"
         "                     [--variant NAME] [--extra S] [--list-events]\n\n"
         "Replays the mission of the on-board log LOG (onboard.rvlog of `rvplayer fly --model`) with the\n"
         "reference autopilot in the loop and the identified model as the vehicle (paper Algorithm 1):\n"
         "recorded events at their timestamps, the most recent recorded disturbance re-applied, state\n"
         "synchronisation every K-th state record, sensors synthesised from the replayed state. The\n"
         "options form the what-if policy. Writes into DIR:\n"
         "  replay.csv     the replayed trace (every tick): state, motor commands, armed, synced\n"
         "  recorded.csv   the log's state records\n"
         "  outcome.json   policy, accident of the replay, whether the recorded accident is reproduced,\n"
         "                 error vs the recording before the accident, every event and what happened to it\n"
         "  replay.svg     recorded vs replayed position and attitude\n\n"
         "options:\n"
         "  --model FILE            the identified model the vehicle ran (`rvplayer sysid`)\n"
         "  --scenario FILE         accident definition, planned mission and obstacle map (the\n"
         "                          investigator's knowledge of the site); default: crash only, no map\n"
         "  --accident FILE         the recorded accident (accident.json); default: LOG's directory's\n"
         "                          accident.json if there is one\n"
         "  --boot ID               the power-up to read when the card holds several (`rvplayer log\n"
         "                          stats` lists them; default: the last that armed)\n"
         "  --disable-event N       skip replay event N (see --list-events); repeatable\n"
         "  --no-disturbance        do not re-apply the recorded disturbances\n"
         "  --sensor SPEC           per-sensor source, e.g. gps=recorded,imu=off (sensors imu gps baro\n"
         "                          mag rangefinder; sources synthesised recorded off)\n"
         "  --set-threshold N=V     replace parameter / safety-check threshold N by V for the whole\n"
         "                          replay (recorded sets of N are ignored); repeatable\n"
         "  --sync-every K          synchronise the state at every K-th state record (default 1;\n"
         "                          0 = no synchronisation, as --no-sync)\n"
         "  --no-sync               no state synchronisation\n"
         "  --sync-source S         what a sync writes: recorded (the state record; default) or\n"
         "                          correction (the correction the vanilla replay needed there:\n"
         "                          for what-ifs that leave the recorded path; replays as the\n"
         "                          diagnosis' what-ifs do, e.g. with --extra 10 and an accident\n"
         "                          in the log, no disturbance is held past the log's end)\n"
         "  --variant NAME          controller-code variant: no_crash_check, crash_check_angle_only\n"
         "  --extra S               keep replaying S seconds past the end of the log (default 2, as\n"
         "                          the diagnosis: a log ends at its accident, and a replay meeting it\n"
         "                          a few ticks later must not run out of log first; 0 stops there)\n"
         "  --list-events           print the replay events with their numbers and exit\n\n"
         "exit status: 0 replayed, 1 bad log/model/scenario or I/O error, 2 usage error\n\n"
         "examples:\n"
         "  rvplayer replay out/mot/onboard.rvlog --model quad.model --scenario scenarios/motivating_example.txtpb --out out/rep\n"
         "  rvplayer replay out/mot/onboard.rvlog --model quad.model --list-events\n"
         "  # the motivating example without its tampered update (log event 10), as the diagnosis' what-ifs run:\n"
         "  rvplayer replay out/mot/onboard.rvlog --model quad.model --scenario scenarios/motivating_example.txtpb \\\n"
         "    --disable-event 10 --sync-source correction --extra 10 --out out/rep_whatif\n";
}

std::pair<std::string, float> parse_threshold(const std::string& v) {
  const size_t eq = v.find('=');
  if (eq == std::string::npos || eq == 0) throw UsageError{"--set-threshold needs NAME=VALUE, got '" + v + "'"};
  return {v.substr(0, eq), static_cast<float>(parse_double("--set-threshold " + v.substr(0, eq), v.substr(eq + 1)))};
}

int replay_run(const std::vector<std::string>& args) {
  std::string log_path, model_path, out_dir, scenario_path, accident_path;
  rvp::logfile::LoadOptions load;
  bool list = false;
  rvp::replay::ReplayPolicy policy;
  rvp::replay::ReplayOptions options;
  options.extra_s = rvp::forensics::diagnosis_replay_options().extra_s;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--model") model_path = value();
    else if (a == "--out") out_dir = value();
    else if (a == "--scenario") scenario_path = value();
    else if (a == "--accident") accident_path = value();
    else if (a == "--boot") load = parse_boot_option(a, value());
    else if (a == "--disable-event") policy.disabled_events.insert(parse_int(a, value()));
    else if (a == "--no-disturbance") policy.disturbances = false;
    else if (a == "--sensor") {
      try {
        rvp::replay::parse_sensor_sources(value(), &policy.sensors);
      } catch (const std::invalid_argument& e) {
        throw UsageError{std::string("--sensor: ") + e.what()};
      }
    } else if (a == "--set-threshold") policy.thresholds.insert(parse_threshold(value()));
    else if (a == "--sync-every") {
      const int k = parse_int(a, value());  // refuses negatives
      if (k == 0) policy.state_sync = false;
      else policy.sync_every = k;
    }
    else if (a == "--no-sync") policy.state_sync = false;
    else if (a == "--sync-source") {
      try {
        policy.sync_source = rvp::replay::parse_sync_source(value());
      } catch (const std::invalid_argument& e) {
        throw UsageError{std::string("--sync-source: ") + e.what()};
      }
    }
    else if (a == "--variant") policy.controller_variant = value();
    else if (a == "--extra") {
      options.extra_s = parse_double(a, value());
      if (!(options.extra_s >= 0.0)) throw UsageError{"--extra needs seconds >= 0, got '" + args[i] + "'"};
    }
    else if (a == "--list-events") list = true;
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option '" + a + "'"};
    else if (log_path.empty()) log_path = a;
    else throw UsageError{"only one LOG, got a second: '" + a + "'"};
  }
  if (log_path.empty()) throw UsageError{"missing LOG (an onboard.rvlog)"};
  if (model_path.empty()) throw UsageError{"missing --model FILE"};
  if (out_dir.empty() && !list) throw UsageError{"missing --out DIR"};

  const LogInputPaths paths{log_path, model_path, scenario_path, accident_path, load};
  rvp::replay::ReplayInput in;
  try {
    in = load_log_replay_input(paths, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "rvplayer replay: " << e.what() << "\nnothing written\n";
    return kExitFailure;
  }
  if (lacks_site_map(paths, in)) {
    std::cerr << "warning: the recorded accident is a " << in.accident.recorded_kind
              << " but no --scenario gives the site's obstacle map: the replay cannot reproduce it\n";
  }
  if (list) {
    for (size_t i = 0; i < in.events.size(); ++i) std::cout << i << "  " << rvp::replay::describe(in.events[i]) << "\n";
    return kExitOk;
  }
  const std::string refused = rvp::replay::refused_threshold(policy, in.quad());
  if (!refused.empty()) throw UsageError{"--set-threshold " + refused};
  for (int id : policy.disabled_events) {
    if (id >= static_cast<int>(in.events.size())) {
      throw UsageError{"--disable-event " + std::to_string(id) + ": the log has " + std::to_string(in.events.size()) +
                       " replay events (see --list-events)"};
    }
  }
  rvp::replay::ReplayOutcome o;
  try {
    o = rvp::replay::replay(in, policy, options);
  } catch (const std::invalid_argument& e) {
    throw UsageError{e.what()};
  }
  try {
    rvp::replay::write_replay_outputs(in, o, out_dir);
  } catch (const std::exception& e) {
    std::cerr << "rvplayer replay: " << e.what() << "\n";
    return kExitFailure;
  }
  std::cout << rvp::replay::outcome_line(o) << "\n";
  return kExitOk;
}

}  // namespace

const Command& replay_command() {
  static const Command c{"replay", "replay a logged mission under a what-if policy; write trace, outcome, plot",
                         replay_help, replay_run};
  return c;
}

}  // namespace rvp::cli
