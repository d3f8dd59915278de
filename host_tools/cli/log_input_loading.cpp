#include "host_tools/cli/log_input_loading.hpp"

#include <filesystem>

#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/logfile/log_file.hpp"
#include "host_tools/logfile/model_file.hpp"
#include "host_tools/replay/log_replay_input.hpp"

namespace rvp::cli {

rvp::replay::ReplayInput load_log_replay_input(const LogInputPaths& paths) {
  const rvp::logfile::LogFile log = rvp::logfile::load_log(paths.log);
  rvp::replay::ReplayInput in = rvp::replay::replay_input_from_log(log, rvp::logfile::load_model_file(paths.model));
  if (!paths.scenario.empty()) {
    in.accident = rvp::replay::accident_spec_from(rvp::fieldsim::load_scenario_file(paths.scenario));
  }
  std::string accident = paths.accident;
  if (accident.empty()) {
    const auto guess = std::filesystem::path(paths.log).parent_path() / "accident.json";
    if (std::filesystem::exists(guess)) accident = guess.string();
  }
  if (!accident.empty()) rvp::replay::read_accident_json(accident, &in.accident);
  return in;
}

}  // namespace rvp::cli
