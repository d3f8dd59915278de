#include "host_tools/sysid/sysid_run.hpp"

#include <cstdio>
#include <sstream>

#include "host_tools/report/svg_plot.hpp"
#include "host_tools/sysid/model_file.hpp"

namespace rvp::sysid {
namespace {

using rvp::core::model::IdentifiedModel;
using rvp::core::model::ModelVehicle;

void fill_metrics(rvp::proto::FitMetrics* f, const StateStats& s) {
  f->clear_nrmse(); f->clear_r2(); f->clear_e_q3(); f->clear_e_iqr();
  for (size_t i = 0; i < 12; ++i) {
    f->add_nrmse(static_cast<float>(s.nrmse[i]));
    f->add_r2(static_cast<float>(s.r2[i]));
    f->add_e_q3(static_cast<float>(s.q3[i]));
    f->add_e_iqr(static_cast<float>(s.iqr[i]));
  }
  f->set_samples(s.samples);
}

std::vector<TraceEvaluation> evaluate_all(const IdentifiedModel& m, const std::vector<ProfileTrace>& traces,
                                          size_t from, size_t to) {
  std::vector<TraceEvaluation> out;
  for (size_t i = from; i < to; ++i) out.push_back(evaluate_trace(m, traces[i]));
  return out;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

SysidOutcome run_sysid(const SysidRequest& req) {
  SysidOutcome o;
  for (const std::string& p : req.fit) o.traces.push_back(read_profile_trace(p));
  o.fit_count = o.traces.size();
  for (const std::string& p : req.held_out) o.traces.push_back(read_profile_trace(p));
  for (const ProfileTrace& t : o.traces) {
    if (t.vehicle != req.vehicle) {
      throw TraceError(t.path + ":1: vehicle=" + vehicle_name(t.vehicle) + ", expected vehicle=" +
                       vehicle_name(req.vehicle) + " (--vehicle)");
    }
  }
  std::vector<FitTrace> fit;
  for (size_t i = 0; i < o.fit_count; ++i) fit.push_back({&o.traces[i], measure_derivative(o.traces[i])});
  o.model = identify(req.vehicle, fit, &o.identification);

  const std::vector<TraceEvaluation> all = evaluate_all(o.model, o.traces, 0, o.traces.size());
  o.emax_stats = pooled_stats(o.model.vehicle, all);
  for (size_t i = 0; i < 12; ++i) o.model.e_max[i] = static_cast<float>(o.emax_stats.e_max[i]);
  const bool held = o.traces.size() > o.fit_count;
  const std::vector<TraceEvaluation> scored(all.begin() + static_cast<long>(held ? o.fit_count : 0), all.end());
  o.held_out_stats = pooled_stats(o.model.vehicle, scored);

  o.file = to_proto(o.model);
  fill_metrics(o.file.mutable_fit(), o.held_out_stats);
  for (size_t i = 0; i < o.traces.size(); ++i) {
    rvp::proto::TraceDigest* d = o.file.add_profile_traces();
    d->set_name(o.traces[i].name);
    d->set_sha256(std::string(o.traces[i].sha256.begin(), o.traces[i].sha256.end()));
    d->set_samples(o.traces[i].samples.size());
    d->set_held_out(i >= o.fit_count);
  }
  return o;
}

ProfileOutcome run_profile(const IdentifiedModel& m, const std::vector<std::string>& paths) {
  ProfileOutcome o;
  for (const std::string& p : paths) o.traces.push_back(read_profile_trace(p));
  for (const ProfileTrace& t : o.traces) {
    if (static_cast<int>(t.vehicle) != static_cast<int>(m.vehicle)) {
      throw TraceError(t.path + ":1: vehicle=" + vehicle_name(t.vehicle) + ", but the model is for " +
                       vehicle_name(static_cast<rvp::proto::VehicleType>(m.vehicle)));
    }
  }
  o.evaluations = evaluate_all(m, o.traces, 0, o.traces.size());
  o.stats = pooled_stats(m.vehicle, o.evaluations);
  return o;
}

std::string format_report(const IdentifiedModel& m, const StateStats& s, const std::string& label) {
  std::ostringstream out;
  out << "model: " << (m.vehicle == ModelVehicle::kQuad ? "quad" : "rover") << ", digest ";
  char dig[24];
  std::snprintf(dig, sizeof dig, "%016llx", static_cast<unsigned long long>(m.digest));
  out << dig << ", dt " << fmt("%.4f", m.dt_s) << " s\ncoefficients:\n";
  const auto print = [&](const auto& names, const auto& values) {
    for (size_t i = 0; i < names.size(); ++i) out << "  " << names[i] << " = " << fmt("%.6g", values[i]) << "\n";
  };
  if (m.vehicle == ModelVehicle::kQuad) print(m.quad.kNames, m.quad.to_array());
  else print(m.rover.kNames, m.rover.to_array());
  out << "metrics on " << label << " (" << s.samples << " samples per state):\n"
      << "  state    deriv_R2   one-step_NRMSE   E_q3        E_iqr       E_max\n";
  for (int i = 0; i < 12; ++i) {
    if (!rvp::core::model::model_uses_state(m.vehicle, i)) continue;
    const auto ii = static_cast<size_t>(i);
    char line[160];
    std::snprintf(line, sizeof line, "  %-7s  %8.4f   %12.3e   %10.3e  %10.3e  %10.3e\n", state_name(i), s.r2[ii],
                  s.nrmse[ii], s.q3[ii], s.iqr[ii], s.e_max[ii]);
    out << line;
  }
  out << "  (deriv_R2 of vel_* and rate_* is the R2 of the modelled vs measured linear/angular acceleration)\n";
  return out.str();
}

std::vector<std::string> write_residual_plots(const std::vector<TraceEvaluation>& evals, ModelVehicle v,
                                              const std::string& prefix, size_t max_traces) {
  std::vector<std::string> paths;
  const std::vector<int> axes = v == ModelVehicle::kQuad ? std::vector<int>{3, 4, 5, 9, 10, 11} : std::vector<int>{3, 4, 11};
  for (size_t t = 0; t < evals.size() && t < max_traces; ++t) {
    const TraceEvaluation& e = evals[t];
    std::vector<std::string> plots;
    for (int i : axes) {
      const auto ii = static_cast<size_t>(i);
      rvp::report::SvgSeries meas{"measured", "#1f77b4", {}, {}}, model{"model", "#ff7f0e", {}, {}},
          res{"residual", "#2ca02c", {}, {}};
      for (size_t k = 0; k < e.measured.d.size(); ++k) {
        if (!e.measured.valid[k]) continue;
        const double ts = static_cast<double>(e.trace->samples[k].t_us) * 1e-6;
        meas.x.push_back(ts); meas.y.push_back(e.measured.d[k][ii]);
        model.x.push_back(ts); model.y.push_back(e.model[k][ii]);
        res.x.push_back(ts); res.y.push_back(e.measured.d[k][ii] - e.model[k][ii]);
      }
      rvp::report::SvgPlotSpec spec;
      spec.title = e.trace->name + ": d/dt " + state_name(i) + " (residual = disturbance estimate)";
      spec.x_label = "t [s]";
      spec.y_label = i < 6 ? "m/s^2" : "rad/s^2";
      plots.push_back(rvp::report::svg_line_plot(spec, {meas, model, res}));
    }
    const std::string path = prefix + "_" + e.trace->name + ".svg";
    rvp::report::write_text_file(path, rvp::report::svg_stack(plots, 900, 300));
    paths.push_back(path);
  }
  return paths;
}

}  // namespace rvp::sysid
