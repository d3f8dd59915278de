// The sysid and profile workflows behind `rvplayer sysid` / `rvplayer profile`, as library calls
// (the CLI and the tests use the same code). Host only.
//
// run_sysid: read the fit and held-out traces (ProfileTrace checks), identify the coefficients on
// the fit traces only, profile E_max = Q3 + 1.5·IQR of the one-step deviations over ALL given
// profile runs (fit and held-out: "through a number of profile runs"), score the fit metrics
// (R², NRMSE) on the held-out traces (on the fit traces when none is held out), and build the
// VehicleModel with the traces' SHA-256 digests.
// run_profile: evaluate an existing model on traces (report only).
#pragma once
#include <string>
#include <vector>

#include "host_tools/sysid/identification.hpp"
#include "host_tools/sysid/model_evaluation.hpp"
#include "model.pb.h"

namespace rvp::sysid {

struct SysidRequest {
  rvp::proto::VehicleType vehicle = rvp::proto::VEHICLE_UNKNOWN;
  std::vector<std::string> fit;       // profile.csv paths or flight directories
  std::vector<std::string> held_out;  // evaluation only
};

struct SysidOutcome {
  rvp::core::model::IdentifiedModel model;
  rvp::proto::VehicleModel file;
  IdentificationReport identification;
  StateStats held_out_stats;  // or fit stats when nothing is held out
  StateStats emax_stats;      // all traces
  std::vector<ProfileTrace> traces;  // fit first, then held-out
  size_t fit_count = 0;
};

SysidOutcome run_sysid(const SysidRequest& req);

struct ProfileOutcome {
  StateStats stats;
  std::vector<ProfileTrace> traces;
  std::vector<TraceEvaluation> evaluations;
};

ProfileOutcome run_profile(const rvp::core::model::IdentifiedModel& m, const std::vector<std::string>& paths);

// Human-readable fit report (coefficients, lags, per-axis R², per-state NRMSE, E_max).
std::string format_report(const rvp::core::model::IdentifiedModel& m, const StateStats& stats,
                          const std::string& stats_label);

// Residual plots (measured vs modelled derivative and residual per axis) of the first
// `max_traces` evaluations, as one SVG per trace: <prefix>_<trace name>.svg. Returns the paths.
std::vector<std::string> write_residual_plots(const std::vector<TraceEvaluation>& evals,
                                              rvp::core::model::ModelVehicle v, const std::string& prefix,
                                              size_t max_traces);

}  // namespace rvp::sysid
