#include "host_tools/cli/log_input_loading.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "host_tools/cli/command.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/logfile/log_file.hpp"
#include "host_tools/logfile/model_file.hpp"
#include "host_tools/replay/log_replay_input.hpp"

namespace rvp::cli {

rvp::logfile::LoadOptions parse_boot_option(const std::string& option, const std::string& value) {
  rvp::logfile::LoadOptions o;
  const uint64_t id = parse_u64(option, value);
  if (id > 0xFFFFFFFFull) throw UsageError{option + " needs a boot id (32 bits, `rvplayer log stats` lists them), got '" + value + "'"};
  o.pick_boot = true;
  o.boot_id = static_cast<uint32_t>(id);
  return o;
}

void print_power_ups(const rvp::logfile::LogFile& log, std::ostream& out) {
  if (log.power_ups.size() < 2) return;
  out << "# the card holds " << log.power_ups.size() << " power-ups (each its own clock from 0):\n";
  for (const rvp::logfile::PowerUp& u : log.power_ups) {
    char line[160];
    std::snprintf(line, sizeof line, "#   boot %u: %llu records, t %.1f-%.1f s%s%s\n", u.boot_id,
                  static_cast<unsigned long long>(u.records), static_cast<double>(u.t_first_us) * 1e-6,
                  static_cast<double>(u.t_last_us) * 1e-6, u.armed ? ", armed" : ", never armed",
                  u.boot_id == log.boot_id ? "  <- read" : "");
    out << line;
  }
  out << "# (default: the last power-up that armed; --boot ID reads another)\n";
}

rvp::replay::ReplayInput load_log_replay_input(const LogInputPaths& paths, std::ostream& note) {
  const rvp::logfile::LogFile log = rvp::logfile::load_log(paths.log, paths.load);
  print_power_ups(log, note);
  rvp::replay::ReplayInput in = rvp::replay::replay_input_from_log(log, rvp::logfile::load_model_file(paths.model));
  const std::string vehicle = in.quad() ? "quad" : "rover";
  if (!paths.scenario.empty()) {
    const rvp::proto::Scenario sc = rvp::fieldsim::load_scenario_file(paths.scenario);
    const bool quad_site = sc.vehicle() == rvp::proto::VEHICLE_QUAD;
    if (quad_site != in.quad()) {
      throw std::invalid_argument(paths.scenario + ": a " + (quad_site ? "quad" : "rover") + " scenario, but " +
                                  paths.log + " is a " + vehicle + " log: give the scenario the flight flew");
    }
    in.accident = rvp::replay::accident_spec_from(sc);
  }
  std::string accident = paths.accident;
  if (accident.empty()) {
    const auto guess = std::filesystem::path(paths.log).parent_path() / "accident.json";
    if (std::filesystem::exists(guess)) accident = guess.string();
  }
  if (!accident.empty()) {
    rvp::replay::read_accident_json(accident, &in.accident);
    const std::string& recorded = in.accident.recorded_vehicle;
    if (!recorded.empty() && recorded != vehicle) {
      throw std::invalid_argument(accident + ": the accident of a " + recorded + " flight, but " + paths.log +
                                  " is a " + vehicle + " log");
    }
  }
  return in;
}

bool lacks_site_map(const LogInputPaths& paths, const rvp::replay::ReplayInput& in) {
  const std::string& kind = in.accident.recorded_kind;
  return paths.scenario.empty() && in.accident.recorded_happened.value_or(false) &&
         (kind == "crash:obstacle" || kind == "collision");
}

}  // namespace rvp::cli
