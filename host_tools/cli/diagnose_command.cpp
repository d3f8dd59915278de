// rvplayer diagnose: root-cause analysis of an accident from the on-board log (paper §IV).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>

#include "host_tools/cli/command.hpp"
#include "host_tools/cli/log_input_loading.hpp"
#include "host_tools/forensics/diagnosis.hpp"
#include "host_tools/report/diagnosis_report.hpp"

namespace rvp::cli {
namespace {

void diagnose_help(std::ostream& out) {
  out << "usage: rvplayer diagnose LOG --model FILE --out DIR [--scenario FILE] [--accident FILE] [--boot ID]\n"
         "                       [--threads N] [--seed N] [--max-replays N]\n\n"
         "Finds the root cause of the accident recorded in LOG (onboard.rvlog of `rvplayer fly --model`):\n"
         "replays the mission; if the vanilla replay reproduces the accident, searches (NSGA-II) for the\n"
         "smallest set of recorded events to disable / safety-check thresholds to change that avoids it\n"
         "(or reports an external disturbance); otherwise validates the sensors along the state\n"
         "computation graph to find the spoofed one(s) and the spoofing start time. Prints progress and\n"
         "the verdict line; writes DIR/report.json and DIR/report.html.\n\n"
         "report.json: verdict and kind, the events and thresholds searched, the search's Pareto front\n"
         "and history, the validation steps along the graph (each with its evidence), and each spoofed\n"
         "sensor with its start time and start_evidence: the replay-error curve that placed it, its\n"
         "unit and smoothing, kink or step, and its peak against its threshold (an onset barely above\n"
         "its threshold is weaker evidence). report.html: the same with the plots.\n\n"
         "options:\n"
         "  --model FILE     the identified model the vehicle ran (`rvplayer sysid`)\n"
         "  --scenario FILE  accident definition, planned mission and obstacle map of the site\n"
         "  --accident FILE  accident.json (default: accident.json next to LOG, if present)\n"
         "  --boot ID        the power-up to read when the card holds several (`rvplayer log stats`\n"
         "                   lists them; default: the last that armed)\n"
         "  --threads N      parallel replays, N >= 1 (default 2)\n"
         "  --seed N         search seed (default 1)\n"
         "  --max-replays N  replay budget of the what-if search (default 300): no generation starts\n"
         "                   once N distinct replays are done; the first one (each recorded event and\n"
         "                   threshold alone, its companions) always runs and a started one finishes,\n"
         "                   so a small N is exceeded by up to one generation\n\n"
         "exit status: 0 diagnosed, 1 bad input or I/O error, 2 usage error\n\n"
         "example:\n"
         "  rvplayer diagnose out/mot/onboard.rvlog --model quad.model --scenario scenarios/motivating_example.txtpb --out out/mot_diag\n";
}

int diagnose_run(const std::vector<std::string>& args) {
  std::string log_path, model_path, out_dir, scenario_path, accident_path;
  rvp::logfile::LoadOptions load;
  rvp::forensics::DiagnosisOptions opt;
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
    else if (a == "--threads") opt.threads = static_cast<unsigned>(parse_int_at_least(a, value(), 1));
    else if (a == "--seed") opt.seed = parse_u64(a, value());
    else if (a == "--max-replays") opt.max_replays = static_cast<size_t>(parse_int(a, value()));
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option '" + a + "'"};
    else if (log_path.empty()) log_path = a;
    else throw UsageError{"only one LOG, got a second: '" + a + "'"};
  }
  if (log_path.empty()) throw UsageError{"missing LOG (an onboard.rvlog)"};
  if (model_path.empty()) throw UsageError{"missing --model FILE"};
  if (out_dir.empty()) throw UsageError{"missing --out DIR"};
  const LogInputPaths paths{log_path, model_path, scenario_path, accident_path, load};
  rvp::replay::ReplayInput in;
  try {
    in = load_log_replay_input(paths, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "rvplayer diagnose: " << e.what() << "\n";
    return kExitFailure;
  }
  // Without the site's map the replay cannot meet the obstacle, and the search would blame the
  // wind for a crash it never saw.
  if (lacks_site_map(paths, in)) {
    std::cerr << "rvplayer diagnose: the recorded accident is a " << in.accident.recorded_kind
              << ": give --scenario FILE, the scenario with the site's obstacle map\n";
    return kExitFailure;
  }
  // The report goes there at the end: find out now, not after minutes of replays.
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir)) {
    std::cerr << "rvplayer diagnose: --out " << out_dir << ": cannot create the report directory"
              << (ec ? " (" + ec.message() + ")" : std::string(" (a file is in the way)")) << "\n";
    return kExitFailure;
  }

  const bool tty = isatty(STDERR_FILENO) != 0;
  const size_t budget = opt.max_replays + 8;
  opt.progress = [tty, budget](size_t replays, int best, const std::string& phase) {
    const size_t filled = std::min<size_t>(30, replays * 30 / budget);
    const std::string bar = std::string(filled, '#') + std::string(30 - filled, '.');
    const std::string best_s = best < 0 ? "-" : std::to_string(best);
    std::fprintf(stderr, tty ? "\r[%s] %4zu replays  best changes %s  %-40s" : "[%s] %zu replays  best changes %s  %s\n",
                 bar.c_str(), replays, best_s.c_str(), phase.c_str());
  };
  const rvp::forensics::Diagnosis d = rvp::forensics::diagnose(in, opt);
  if (tty) std::fprintf(stderr, "\n");
  rvp::report::write_diagnosis_report(d, in, log_path, out_dir);
  std::printf("%s\n", d.verdict.c_str());
  std::printf("%zu replays in %.1f s; report: %s/report.html\n", d.replays, d.wall_s, out_dir.c_str());
  return kExitOk;
}

}  // namespace

const Command& diagnose_command() {
  static const Command c{"diagnose", "find the root cause of a recorded accident (what-if replays); write a report",
                         diagnose_help, diagnose_run};
  return c;
}

}  // namespace rvp::cli
