// rvplayer profile: score an identified model on profile traces (fit report + residual plots).
#include <filesystem>
#include <iostream>
#include <string>

#include "host_tools/cli/command.hpp"
#include "host_tools/report/svg_plot.hpp"
#include "host_tools/sysid/model_file.hpp"
#include "host_tools/sysid/sysid_run.hpp"

namespace rvp::cli {
namespace {

void profile_help(std::ostream& out) {
  out << "usage: rvplayer profile --model FILE PROFILE... [--plots PREFIX]\n\n"
         "Runs the identified model (a file from `rvplayer sysid`) over profile traces one step at a\n"
         "time, the way the vehicle's logger does: s^(t) = step(s(t-1), z(t)) with z the lagged\n"
         "command (core/model/command_lag.hpp). Prints per state the R2 of the modelled vs measured\n"
         "derivative (for vel_* and rate_*: linear and angular acceleration), the one-step NRMSE, the\n"
         "deviation quartiles and the E_max these traces would give (Q3 + 1.5 IQR), next to the E_max\n"
         "stored in the model. Use held-out flights (seeds not used for fitting) to judge a model.\n\n"
         "options:\n"
         "  --model FILE    model file (binary, or its .txt text form)\n"
         "  --plots PREFIX  write PREFIX_<trace>.svg residual plots for every trace (default:\n"
         "                  FILE.profile_<trace>.svg for the first two traces)\n\n"
         "exit status: 0 scored, 1 bad model or trace, 2 usage error\n\n"
         "example:\n"
         "  rvplayer profile --model models/quad.model out/profiles/profile_quad_turns_s102\n";
}

int profile_run(const std::vector<std::string>& args) {
  std::string model_path, plots;
  std::vector<std::string> paths;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--model") model_path = value();
    else if (a == "--plots") plots = value();
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option '" + a + "'"};
    else paths.push_back(a);
  }
  if (model_path.empty()) throw UsageError{"missing --model FILE"};
  if (paths.empty()) throw UsageError{"missing PROFILE (a directory from `rvplayer fly --profile-trace`)"};
  try {
    // The plots come after the scoring: a prefix they cannot be written under is said first.
    const std::filesystem::path prefix(plots.empty() ? model_path + ".profile" : plots);
    if (prefix.has_parent_path()) {
      std::error_code ec;
      std::filesystem::create_directories(prefix.parent_path(), ec);
      if (ec || !std::filesystem::is_directory(prefix.parent_path())) {
        throw std::runtime_error("--plots " + prefix.string() + ": cannot create " + prefix.parent_path().string() +
                                 (ec ? " (" + ec.message() + ")" : std::string(" (a file is in the way)")));
      }
    }
    const rvp::proto::VehicleModel file = rvp::sysid::read_model_file(model_path);
    const rvp::core::model::IdentifiedModel m = rvp::sysid::to_identified_model(file, model_path);
    const rvp::sysid::ProfileOutcome o = rvp::sysid::run_profile(m, paths);
    std::cout << rvp::sysid::format_report(m, o.stats, std::to_string(paths.size()) + " trace(s)");
    std::cout << "E_max stored in the model:";
    for (int i = 0; i < 12; ++i) {
      if (rvp::core::model::model_uses_state(m.vehicle, i)) std::cout << " " << rvp::sysid::state_name(i) << "=" << m.e_max[i];
    }
    std::cout << "\n";
    const auto svgs = rvp::sysid::write_residual_plots(o.evaluations, m.vehicle,
                                                       plots.empty() ? model_path + ".profile" : plots,
                                                       plots.empty() ? 2 : o.evaluations.size());
    for (const auto& s : svgs) std::cout << "wrote " << s << "\n";
  } catch (const std::exception& e) {
    std::cerr << "rvplayer profile: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

const Command& profile_command() {
  static const Command c{"profile", "score an identified model on profile traces (R2, NRMSE, E_max, plots)",
                         profile_help, profile_run};
  return c;
}

}  // namespace rvp::cli
