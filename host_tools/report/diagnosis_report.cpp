#include "host_tools/report/diagnosis_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "host_tools/report/svg_plot.hpp"

namespace rvp::report {
namespace {

using rvp::forensics::Diagnosis;
using rvp::forensics::RootCauseSolution;
using rvp::forensics::SpoofedSensor;

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') { o += '\\'; o += c; }
    else if (c == '\n') o += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); o += b; }
    else o += c;
  }
  return o + "\"";
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

template <typename T, typename F>
std::string json_array(const std::vector<T>& v, F item) {
  std::string o = "[";
  for (size_t i = 0; i < v.size(); ++i) o += (i ? "," : "") + item(v[i]);
  return o + "]";
}

std::string solution_json(const Diagnosis& d, const RootCauseSolution& s) {
  auto idx = [](size_t i) { return std::to_string(i); };
  std::string o = "{\"disabled_events\":" + json_array(s.disabled_events, idx);
  o += ",\"disabled_labels\":" + json_array(s.disabled_events, [&](size_t i) { return quoted(d.events[i].label); });
  o += ",\"changed_thresholds\":" +
       json_array(s.changed_thresholds, [&](size_t i) {
         return "{\"name\":" + quoted(d.thresholds[i].name) + ",\"from\":" + num(d.thresholds[i].value) +
                ",\"to\":" + num(s.thresholds[i]) + "}";
       });
  return o + ",\"f1\":" + num(s.f1) + ",\"f2\":" + num(s.f2) + ",\"f3\":" + num(s.f3) + "}";
}

std::string svg(const std::string& plot, int w, int h) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(w) + "\" height=\"" +
         std::to_string(h) + "\">\n" + plot + "</svg>\n";
}

template <typename Samples>
SvgSeries series_of(const Samples& v, const std::string& name, const std::string& colour, int what) {
  SvgSeries s{name, colour, {}, {}};
  for (const auto& x : v) {
    const auto& st = x.state;
    const double t = static_cast<double>(x.t_us) * 1e-6;
    switch (what) {
      case 0: s.x.push_back(static_cast<double>(st.pos_ned_m[1])); s.y.push_back(static_cast<double>(st.pos_ned_m[0])); break;
      case 1: s.x.push_back(t); s.y.push_back(-static_cast<double>(st.pos_ned_m[2])); break;
      case 2: s.x.push_back(t); s.y.push_back(static_cast<double>(st.euler_rad[0]) * 57.29577951308232); break;
      default: s.x.push_back(t); s.y.push_back(static_cast<double>(st.euler_rad[1]) * 57.29577951308232); break;
    }
  }
  return s;
}

std::string state_plots(const Diagnosis& d, const rvp::replay::ReplayInput& in) {
  std::string o;
  const char* titles[] = {"Trajectory, top view (x: east m, y: north m)", "Altitude (m) over time (s)",
                          "Roll (deg) over time (s)", "Pitch (deg) over time (s)"};
  for (int what = 0; what < 4; ++what) {
    std::vector<SvgSeries> ss{series_of(in.states, "recorded", "#1f77b4", what),
                              series_of(d.vanilla.trace, "vanilla replay", "#d62728", what)};
    if (d.best_whatif) ss.push_back(series_of(d.best_whatif->trace, "minimal what-if", "#2ca02c", what));
    SvgPlotSpec spec;
    spec.title = titles[what];
    spec.height_px = what == 0 ? 420 : 260;
    o += svg(svg_line_plot(spec, ss), spec.width_px, spec.height_px);
  }
  return o;
}

// The start time's evidence in one sentence: which curve, at which scale, how far above its
// threshold (a barely significant onset is weaker evidence than one far above it).
std::string onset_evidence(const SpoofedSensor& sp) {
  const auto& a = sp.analysis;
  const std::string name = rvp::forensics::sensor_name(sp.sensor);
  if (!a.start_s) {
    return name + ": no onset placed (on no curve and at no smoothing does the second derivative make an excursion "
           "above its threshold that ends before the accident); plotted: " + sp.curve + " smoothed over " +
           num(sp.smooth_s) + " s, threshold " + num(a.threshold);
  }
  return name + ": onset at t=" + num(*a.start_s) + " s from " + sp.curve + " smoothed over " + num(sp.smooth_s) +
         " s, as a " + (a.step ? "step (doublet of the second derivative)" : "kink (first peak of the second derivative)") +
         ": peak " + num(a.peak) + " vs threshold " + num(a.threshold) + " (" + num(a.threshold > 0.0 ? a.peak / a.threshold : 0.0) +
         "x)";
}

std::string start_evidence_json(const SpoofedSensor& s) {
  if (!s.start_s) return "null";
  const auto& a = s.analysis;
  return "{\"curve\":" + quoted(s.curve) + ",\"unit\":" + quoted(s.curve_unit) + ",\"smooth_s\":" + num(s.smooth_s) +
         ",\"shape\":" + quoted(a.step ? "step" : "kink") + ",\"peak\":" + num(a.peak) + ",\"threshold\":" + num(a.threshold) + "}";
}

std::string spoofing_plots(const Diagnosis& d) {
  std::string o;
  for (const auto& sp : d.spoofed) {
    if (sp.conservative || sp.analysis.t_s.empty()) continue;
    const auto& a = sp.analysis;
    SvgSeries err{"e(t) smoothed", "#1f77b4", a.t_s, a.error_smooth};
    SvgSeries dd{"second derivative", "#d62728", a.t_s, a.second_deriv};
    std::vector<SvgSeries> top{err}, bottom{dd};
    if (a.start_s) {
      double lo = 0.0, hi = 0.0;
      for (double v : a.second_deriv) { lo = std::min(lo, v); hi = std::max(hi, v); }
      bottom.push_back({"detected start", "#000000", {*a.start_s, *a.start_s}, {lo, hi}});
      double elo = 0.0, ehi = 0.0;
      for (double v : a.error_smooth) { elo = std::min(elo, v); ehi = std::max(ehi, v); }
      top.push_back({"detected start", "#000000", {*a.start_s, *a.start_s}, {elo, ehi}});
    }
    const std::string unit = sp.curve_unit.empty() ? "?" : sp.curve_unit;
    SvgPlotSpec s1;
    s1.title = std::string(rvp::forensics::sensor_name(sp.sensor)) + ": replay error e(t), " + sp.curve + " (" + unit +
               "), smoothed over " + num(sp.smooth_s) + " s";
    SvgPlotSpec s2;
    s2.title = "Second derivative of e (" + unit + "/s^2)";
    o += "<p>" + html_escape(onset_evidence(sp)) + "</p>\n";
    o += svg(svg_line_plot(s1, top), s1.width_px, s1.height_px);
    o += svg(svg_line_plot(s2, bottom), s2.width_px, s2.height_px);
  }
  return o;
}

std::string search_plots(const Diagnosis& d) {
  if (d.search.history.empty()) return "";
  SvgSeries best{"fewest changes on the feasible front", "#2ca02c", {}, {}};
  SvgSeries nfeas{"feasible in population", "#1f77b4", {}, {}};
  for (const auto& g : d.search.history) {
    double b = NAN;
    for (const auto& f : g.front) b = std::isnan(b) ? f[0] + f[1] : std::min(b, f[0] + f[1]);
    best.x.push_back(static_cast<double>(g.evaluations));
    best.y.push_back(b);
    nfeas.x.push_back(static_cast<double>(g.evaluations));
    nfeas.y.push_back(static_cast<double>(g.feasible));
  }
  SvgPlotSpec s1;
  s1.title = "NSGA-II progress over evaluations";
  SvgSeries front{"Pareto front (f1+f2 vs f3)", "#d62728", {}, {}};
  for (const auto& s : d.search.front) {
    front.x.push_back(s.f1 + s.f2);
    front.y.push_back(s.f3);
  }
  SvgPlotSpec s2;
  s2.title = "Pareto front: changes (f1 + f2) vs threshold change L2 (f3)";
  return svg(svg_line_plot(s1, {best, nfeas}), s1.width_px, s1.height_px) +
         svg(svg_line_plot(s2, {front}), s2.width_px, s2.height_px);
}

std::string evidence_rows(const Diagnosis& d) {
  std::string o;
  auto row = [&](const std::string& replay, const std::string& showed) {
    o += "<tr><td>" + html_escape(replay) + "</td><td>" + html_escape(showed) + "</td></tr>\n";
  };
  row("vanilla replay (" + d.vanilla.policy + ")",
      std::string(d.vanilla_reproduced ? "reproduces" : "does not reproduce") + " the recorded accident" +
          (d.vanilla.accident.happened ? " (" + d.vanilla.accident.kind + " at t=" + num(d.vanilla.accident.t_s) + " s)" : ""));
  if (!d.search.history.empty() || d.search.replays > 0) {
    row("replay without disturbances", d.search.disturbance_off_avoids ? "accident avoided" : "accident still happens");
    for (const auto& s : d.search.minimal) {
      std::string what;
      for (size_t i : s.disabled_events) what += "disable " + d.events[i].label + "; ";
      for (size_t i : s.changed_thresholds) what += d.thresholds[i].name + "=" + num(s.thresholds[i]) + "; ";
      row("minimal what-if: " + what, "accident avoided, pre-accident trace still matches");
    }
  }
  for (const auto& st : d.validation.steps) {
    row(std::string("validate ") + rvp::forensics::sensor_name(st.sensor), std::string(st.check.consistent ? "genuine: " : "SPOOFED: ") + st.check.evidence);
  }
  return o;
}

}  // namespace

std::string diagnosis_json(const Diagnosis& d) {
  using namespace rvp::forensics;
  std::string o = "{\n";
  o += "\"verdict\":" + quoted(d.verdict) + ",\n";
  o += "\"kind\":" + quoted(kind_name(d.kind)) + ",\n";
  o += "\"vanilla_reproduced\":" + std::string(d.vanilla_reproduced ? "true" : "false") + ",\n";
  o += "\"replays\":" + std::to_string(d.replays) + ",\n";
  o += "\"wall_s\":" + num(d.wall_s) + ",\n";
  o += "\"events\":" + json_array(d.events, [](const EventCandidate& e) {
         return "{\"t_s\":" + num(e.t_s) + ",\"label\":" + quoted(e.label) + "}";
       }) + ",\n";
  o += "\"thresholds\":" + json_array(d.thresholds, [](const ThresholdCandidate& t) {
         return "{\"name\":" + quoted(t.name) + ",\"value\":" + num(t.value) + ",\"lower\":" + num(t.lower) +
                ",\"upper\":" + num(t.upper) + "}";
       }) + ",\n";
  o += "\"search\":{\"verdict\":" + quoted(verdict_name(d.search.verdict)) +
       ",\"replays\":" + std::to_string(d.search.replays) + ",\"evaluations\":" + std::to_string(d.search.evaluations) +
       ",\"generations\":" + std::to_string(d.search.generations) +
       ",\"stopped_stable\":" + (d.search.stopped_stable ? "true" : "false") +
       ",\"disturbance_off_avoids\":" + (d.search.disturbance_off_avoids ? "true" : "false") +
       ",\"minimal\":" + json_array(d.search.minimal, [&](const RootCauseSolution& s) { return solution_json(d, s); }) +
       ",\"front\":" + json_array(d.search.front, [&](const RootCauseSolution& s) { return solution_json(d, s); }) +
       ",\"history\":" + json_array(d.search.history, [](const GenerationStats& g) {
         return "{\"generation\":" + std::to_string(g.generation) + ",\"evaluations\":" + std::to_string(g.evaluations) +
                ",\"feasible\":" + std::to_string(g.feasible) + ",\"front\":" +
                json_array(g.front, [](const std::vector<double>& f) { return json_array(f, [](double x) { return num(x); }); }) + "}";
       }) + "},\n";
  o += "\"validation\":{\"path\":" + quoted(d.validation.path) + ",\"steps\":" +
       json_array(d.validation.steps, [](const ValidationStep& s) {
         return "{\"sensor\":" + quoted(sensor_name(s.sensor)) + ",\"consistent\":" + (s.check.consistent ? "true" : "false") +
                ",\"error\":" + num(s.check.error) + ",\"tolerance\":" + num(s.check.tolerance) +
                ",\"evidence\":" + quoted(s.check.evidence) + "}";
       }) + "},\n";
  o += "\"spoofed\":" + json_array(d.spoofed, [](const SpoofedSensor& s) {
         return "{\"sensor\":" + quoted(sensor_name(s.sensor)) + ",\"conservative\":" + (s.conservative ? "true" : "false") +
                ",\"start_s\":" + (s.start_s ? num(*s.start_s) : std::string("null")) +
                ",\"start_evidence\":" + start_evidence_json(s) + "}";
       }) + "\n";
  return o + "}\n";
}

std::string diagnosis_html(const Diagnosis& d, const rvp::replay::ReplayInput& in, const std::string& log_name) {
  std::string o = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>RVPlayer diagnosis: " +
                  html_escape(log_name) + "</title>\n<style>body{font-family:sans-serif;max-width:960px;margin:auto}"
                  "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px;text-align:left}"
                  ".verdict{font-size:1.3em;background:#fff3cd;padding:8px}</style></head><body>\n";
  o += "<h1>RVPlayer diagnosis</h1>\n<p>log: " + html_escape(log_name) + "; " + std::to_string(d.replays) +
       " replays; analysis " + num(d.wall_s) + " s</p>\n";
  o += "<p class=\"verdict\" id=\"verdict\">" + html_escape(d.verdict) + "</p>\n";
  o += "<h2>Evidence</h2>\n<table><tr><th>replay</th><th>showed</th></tr>\n" + evidence_rows(d) + "</table>\n";
  o += "<h2>Recorded vs replayed</h2>\n" + state_plots(d, in);
  const std::string sp = spoofing_plots(d);
  if (!sp.empty()) o += "<h2>Spoofing start time (second-derivative analysis)</h2>\n" + sp;
  const std::string se = search_plots(d);
  if (!se.empty()) o += "<h2>What-if search (NSGA-II)</h2>\n" + se;
  return o + "</body></html>\n";
}

void write_diagnosis_report(const Diagnosis& d, const rvp::replay::ReplayInput& input, const std::string& log_name,
                            const std::string& dir) {
  std::filesystem::create_directories(dir);
  write_text_file(dir + "/report.json", diagnosis_json(d));
  write_text_file(dir + "/report.html", diagnosis_html(d, input, log_name));
}

}  // namespace rvp::report
