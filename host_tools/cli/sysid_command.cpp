// rvplayer sysid: identify the on-board model of a vehicle from profile traces; write the model
// file (binary + text), a fit report and residual plots.
#include <filesystem>
#include <iostream>
#include <string>

#include "host_tools/cli/command.hpp"
#include "host_tools/report/svg_plot.hpp"
#include "host_tools/sysid/model_file.hpp"
#include "host_tools/sysid/sysid_run.hpp"

namespace rvp::cli {
namespace {

void sysid_help(std::ostream& out) {
  out << "usage: rvplayer sysid --vehicle quad|rover PROFILE... --out FILE [--held-out PROFILE]...\n"
         "                    [--quiet]\n\n"
         "Grey-box system identification (paper §III-A): fits the coefficients of the on-board model\n"
         "(core/model: quad thrust curve, drag, attitude gains, damping, motor lag; rover throttle,\n"
         "drag, steering, damping, lags) to profile flights by equation-error least squares, then\n"
         "profiles E_max = Q3 + 1.5 IQR of the one-step prediction deviation of every state over all\n"
         "given profile runs (paper Eq. 5). Learns only from what the vehicle records (state estimate,\n"
         "IMU, commands): a PROFILE is a directory written by `rvplayer fly ... --profile-trace`\n"
         "(or its profile.csv).\n\n"
         "Writes FILE (proto/model.proto VehicleModel, binary), FILE.txt (the same in protobuf text\n"
         "form), FILE.report.txt (coefficients, per-axis R2, per-state NRMSE, E_max) and\n"
         "FILE.residuals_<trace>.svg (measured vs modelled accelerations and their difference, the\n"
         "disturbance the logger records, for the first held-out traces). Same traces, same bytes.\n\n"
         "options:\n"
         "  --vehicle quad|rover  the model to identify; every trace must be of this vehicle\n"
         "  --out FILE            model file to write (required)\n"
         "  --held-out PROFILE    a profile used only to score the fit (R2, NRMSE) and for E_max,\n"
         "                        never for fitting; repeatable (use seeds not flown for fitting)\n"
         "  --quiet               print only the file names\n\n"
         "exit status: 0 written, 1 bad/corrupt/too-short trace or I/O error, 2 usage error\n\n"
         "example (or simply scripts/make_models.sh, which flies the profile set first):\n"
         "  rvplayer fly scenarios/profile/profile_quad_steps.txtpb --seed 1 --profile-trace --out p/qs1\n"
         "  rvplayer fly scenarios/profile/profile_quad_turns.txtpb --seed 1 --profile-trace --out p/qt1\n"
         "  rvplayer fly scenarios/profile/profile_quad_steps.txtpb --seed 101 --profile-trace --out p/qs101\n"
         "  rvplayer sysid --vehicle quad p/qs1 p/qt1 --held-out p/qs101 --out models/quad.model\n";
}

rvp::proto::VehicleType parse_vehicle(const std::string& v) {
  if (v == "quad") return rvp::proto::VEHICLE_QUAD;
  if (v == "rover") return rvp::proto::VEHICLE_ROVER;
  throw UsageError{"--vehicle must be quad or rover, got '" + v + "'"};
}

int sysid_run(const std::vector<std::string>& args) {
  rvp::sysid::SysidRequest req;
  std::string out;
  bool quiet = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--vehicle") req.vehicle = parse_vehicle(value());
    else if (a == "--out") out = value();
    else if (a == "--held-out") req.held_out.push_back(value());
    else if (a == "--quiet") quiet = true;
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option '" + a + "'"};
    else req.fit.push_back(a);
  }
  if (req.vehicle == rvp::proto::VEHICLE_UNKNOWN) throw UsageError{"missing --vehicle quad|rover"};
  if (req.fit.empty()) throw UsageError{"missing PROFILE (a directory from `rvplayer fly --profile-trace`)"};
  if (out.empty()) throw UsageError{"missing --out FILE"};
  try {
    const rvp::sysid::SysidOutcome o = rvp::sysid::run_sysid(req);
    const std::filesystem::path parent = std::filesystem::path(out).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    rvp::sysid::write_model_file(o.file, out);
    std::string report = rvp::sysid::format_report(
        o.model, o.held_out_stats, req.held_out.empty() ? "the fit traces (none held out)" : "the held-out traces");
    report += "equation-error R2 on the fit traces:\n";
    for (const auto& a : o.identification.axes) report += "  " + a.axis + " " + std::to_string(a.r2) + "\n";
    rvp::report::write_text_file(out + ".report.txt", report);
    std::vector<rvp::sysid::TraceEvaluation> shown;
    const size_t first = req.held_out.empty() ? 0 : o.fit_count;
    for (size_t i = first; i < o.traces.size() && shown.size() < 2; ++i) {
      shown.push_back(rvp::sysid::evaluate_trace(o.model, o.traces[i]));
    }
    const auto svgs = rvp::sysid::write_residual_plots(shown, o.model.vehicle, out + ".residuals", 2);
    if (!quiet) std::cout << report;
    std::cout << "wrote " << out << ", " << out << ".txt, " << out << ".report.txt";
    for (const auto& s : svgs) std::cout << ", " << s;
    std::cout << "\n";
  } catch (const std::exception& e) {
    std::cerr << "rvplayer sysid: " << e.what() << "\nnothing written\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace

const Command& sysid_command() {
  static const Command c{"sysid", "identify the on-board model and E_max from profile flights", sysid_help,
                         sysid_run};
  return c;
}

}  // namespace rvp::cli
