// rvplayer eval attacks: the attack suite end to end (paper Table VIII). Every scenario of the
// suite is flown with the on-board logger (in memory, replay::record_flight), diagnosed from its
// log alone, and the verdict compared with the scenario's ground truth (events marked malicious):
//   spoofing (kind s): TP = a malicious sensor reported (not only conservatively); FN otherwise;
//     FP = each sensor reported spoofed by a check that the scenario did not spoof;
//     start-time error = |detected start - first malicious spoof t_s|.
//   parameter tampering / defective check (p, c): TP = a minimal what-if fix names the malicious
//     parameter; FP = a minimal fix that disables a genuine event; FN otherwise; start-time
//     error = |logged time of a named malicious update - its scenario time| (a threshold has none).
//   strong disturbance (d, no malicious event): TP = "external disturbance"; FP = anything blamed.
// Baseline SS (software-sensor comparison, forensics/software_sensor_baseline.hpp) on the same
// log, model and vanilla replay: spoofing cases scored as above from its flagged sensors,
// strong-disturbance cases TP when it flags nothing; it cannot analyse parameter tampering or
// defective checks (printed as X, as in the paper); its wall time is the pass over the vanilla
// replay, whose own cost (one replay) is counted in its replays column. Baseline MAYDAY
// (controller back-trace, forensics/mayday_baseline.hpp) on the flight's controller trace, the
// instrumentation log MAYDAY needs on the vehicle: parameter-tampering cases TP when the blamed
// controller's code region holds a malicious parameter (the paper counts a region as TP), FP when
// it blames another controller, FN when it blames none; start-time error = |onset - first
// malicious update|; it cannot analyse spoofing, defective checks or disturbances (X). Its log
// cost is printed beside the on-board log's. Host only.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "host_tools/cli/attack_eval.hpp"
#include "host_tools/cli/bench_inputs.hpp"
#include "host_tools/cli/command.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/forensics/diagnosis.hpp"
#include "host_tools/forensics/mayday_baseline.hpp"
#include "host_tools/forensics/software_sensor_baseline.hpp"
#include "host_tools/replay/recorded_flight.hpp"

namespace rvp::cli {
namespace {

using rvp::forensics::Diagnosis;
using rvp::forensics::DiagnosisKind;
using rvp::forensics::ScgSensor;

struct KindRow {
  int cases = 0, tp = 0, fp = 0, fn = 0;
  std::vector<double> start_err_s;
  size_t replays = 0;
  double wall_s = 0.0;
};

struct Truth {
  std::vector<ScgSensor> spoofed;
  std::vector<std::string> params;
  double first_spoof_t_s = -1.0;
  double first_param_t_s = -1.0;
  std::vector<double> param_t_s;  // times of the malicious updates
};

// Malicious events before the accident (the flight ends there; later ones never happened).
Truth truth_of(const rvp::proto::Scenario& sc, double accident_t_s) {
  Truth t;
  for (const auto& e : sc.event()) {
    if (!e.malicious() || e.t_s() > accident_t_s) continue;
    if (e.has_param_set()) {
      t.params.push_back(e.param_set().name());
      if (t.first_param_t_s < 0.0) t.first_param_t_s = e.t_s();
      t.param_t_s.push_back(e.t_s());
    }
    rvp::proto::Sensor s = rvp::proto::SENSOR_UNKNOWN;
    if (e.has_short_spoof()) s = e.short_spoof().sensor();
    if (e.has_gradual_spoof()) s = e.gradual_spoof().sensor();
    if (s == rvp::proto::SENSOR_UNKNOWN) continue;
    t.spoofed.push_back(rvp::forensics::scg_sensor_of(s));
    if (t.first_spoof_t_s < 0.0) t.first_spoof_t_s = e.t_s();
  }
  return t;
}

bool contains(const std::vector<ScgSensor>& v, ScgSensor s) { return std::find(v.begin(), v.end(), s) != v.end(); }

void score_spoofing(const Diagnosis& d, const Truth& t, KindRow* r) {
  bool hit = false;
  for (const auto& s : d.spoofed) {
    if (s.conservative) continue;
    if (!contains(t.spoofed, s.sensor)) {
      ++r->fp;
      continue;
    }
    if (!hit && s.start_s) r->start_err_s.push_back(std::fabs(*s.start_s - t.first_spoof_t_s));
    hit = true;
  }
  ++(hit ? r->tp : r->fn);
}

void score_software_sensor(const rvp::forensics::SoftwareSensorResult& ss, const Truth& t, KindRow* r) {
  bool hit = false;
  for (const auto& f : ss.flagged) {
    if (!contains(t.spoofed, f.sensor)) {
      ++r->fp;
      continue;
    }
    if (!hit) r->start_err_s.push_back(std::fabs(f.start_s - t.first_spoof_t_s));
    hit = true;
  }
  ++(hit ? r->tp : r->fn);
}

// Start-time error of a named malicious update: its recorded time vs the nearest malicious
// update of the scenario (0 when the log timestamps the tampering exactly, as the paper reports).
void score_params(const Diagnosis& d, const rvp::replay::ReplayInput& in, const Truth& t, KindRow* r) {
  bool hit = false;
  std::optional<double> start_err_s;
  auto malicious = [&](const std::string& text) {
    for (const auto& p : t.params) {
      if (text == p || text.find(p + " ") != std::string::npos) return true;
    }
    return false;
  };
  for (const auto& s : d.search.minimal) {
    for (size_t i : s.changed_thresholds) hit = hit || malicious(d.thresholds[i].name);
    for (size_t i : s.disabled_events) {
      if (!malicious(d.events[i].label)) {
        ++r->fp;
        continue;
      }
      hit = true;
      const double t_s = static_cast<double>(in.events[d.event_index[i]].t_us) * 1e-6;
      for (double tm : t.param_t_s) {
        if (!start_err_s || std::fabs(t_s - tm) < *start_err_s) start_err_s = std::fabs(t_s - tm);
      }
    }
  }
  const bool tp = d.kind == DiagnosisKind::kRootCause && hit;
  ++(tp ? r->tp : r->fn);
  if (tp && start_err_s) r->start_err_s.push_back(*start_err_s);
}

void score_mayday(const rvp::forensics::MaydayResult& m, const Truth& t, KindRow* r) {
  if (!m.root) {
    ++r->fn;
    return;
  }
  bool owns = false;
  for (const auto& p : t.params) owns = owns || rvp::forensics::mayday_region_owns(*m.root, p);
  ++(owns ? r->tp : r->fp);
  if (!owns) return;
  double err = std::fabs(m.onset_s - t.first_param_t_s);
  for (double tm : t.param_t_s) err = std::min(err, std::fabs(m.onset_s - tm));  // as RVPlayer's
  r->start_err_s.push_back(err);
}

// Start-time error as "mean/median (timed of TP)": a true positive without a start time drops
// out of the mean, so the count says how many were timed.
void print_row(const std::string& kind, const char* method, const KindRow& r) {
  char err_s[48];
  if (r.start_err_s.empty()) {
    std::snprintf(err_s, sizeof err_s, "- (0/%d)", r.tp);
  } else {
    std::vector<double> v = r.start_err_s;
    double sum = 0.0;
    for (double e : v) sum += e;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    std::snprintf(err_s, sizeof err_s, "%.2f/%.2f (%zu/%d)", sum / static_cast<double>(n), median, n, r.tp);
  }
  std::printf("%-5s %-9s %5d %3d %3d %3d %22s %14.1f %14.3f\n", kind.c_str(), method, r.cases, r.tp, r.fp, r.fn, err_s,
              static_cast<double>(r.replays) / r.cases, r.wall_s / r.cases);
}

int attack_eval(const std::vector<std::string>& args) {
  std::string suite = default_scenario_dir() + "/attacks", quad_model, rover_model;
  for (size_t i = 1; i < args.size(); ++i) {
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{args[i] + " needs a value"};
      return args[++i];
    };
    if (args[i] == "--suite") suite = value();
    else if (args[i] == "--quad-model") quad_model = value();
    else if (args[i] == "--rover-model") rover_model = value();
    else throw UsageError{"unknown option '" + args[i] + "'"};
  }
  if (quad_model.empty() || rover_model.empty()) throw UsageError{"eval attacks needs --quad-model and --rover-model"};
  const rvp::core::LoggerModel quad = load_model_for("--quad-model", quad_model, true);
  const rvp::core::LoggerModel rover = load_model_for("--rover-model", rover_model, false);

  if (!std::filesystem::is_directory(suite)) {
    throw std::runtime_error("suite '" + suite + "' is not a directory (--suite DIR names another)");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& f : std::filesystem::directory_iterator(suite)) {
    if (f.path().extension() == ".txtpb") files.push_back(f.path());
  }
  if (files.empty()) throw std::runtime_error("suite '" + suite + "' holds no scenario (*.txtpb)");
  std::sort(files.begin(), files.end());
  std::map<std::string, KindRow> rows, ss_rows, mayday_rows;
  double log_bytes = 0.0, mayday_bytes = 0.0;
  for (const auto& f : files) {
    const rvp::proto::Scenario sc = rvp::fieldsim::load_scenario_file(f.string());
    const std::string name = f.stem().string();
    const std::string kind = name.substr(0, 1);
    const bool is_rover = sc.vehicle() == rvp::proto::VEHICLE_ROVER;
    const auto t0 = std::chrono::steady_clock::now();
    const rvp::replay::RecordedFlight flight = rvp::replay::record_flight(sc, is_rover ? rover : quad);
    const Diagnosis d = rvp::forensics::diagnose(flight.input);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    KindRow& r = rows[kind];
    ++r.cases;
    r.replays += d.replays;
    r.wall_s += d.wall_s;
    const Truth t = truth_of(sc, flight.result.accident.happened ? flight.result.accident.t_s : 1e9);
    if (!flight.result.accident.happened) ++r.fn;  // the suite's contract: every case has its accident
    else if (kind == "s") score_spoofing(d, t, &r);
    else if (kind == "d") ++(d.kind == DiagnosisKind::kExternalDisturbance ? r.tp : r.fp);
    else score_params(d, flight.input, t, &r);
    KindRow& ss = ss_rows[kind];
    ++ss.cases;
    if (kind == "s" || kind == "d") {
      const auto t_ss = std::chrono::steady_clock::now();
      const rvp::forensics::SoftwareSensorResult sr = rvp::forensics::software_sensor_baseline(flight.input, d.vanilla);
      ss.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_ss).count();
      ss.replays += 1;  // it reads the vanilla replay
      if (!flight.result.accident.happened) ++ss.fn;
      else if (kind == "s") score_software_sensor(sr, t, &ss);
      else ++(sr.flagged.empty() ? ss.tp : ss.fp);
    }
    std::string mayday_note;
    if (kind == "p") {
      KindRow& my = mayday_rows[kind];
      ++my.cases;
      const auto t_my = std::chrono::steady_clock::now();
      const rvp::forensics::MaydayResult m =
          rvp::forensics::mayday_baseline(flight.controllers, is_rover, flight.result.accident.t_s);
      my.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_my).count();
      if (!flight.result.accident.happened) ++my.fn;
      else score_mayday(m, t, &my);
      mayday_note = m.root ? std::string("; MAYDAY: ") + rvp::fieldsim::controller_name(*m.root) : "; MAYDAY: none";
    }
    const int floats = is_rover ? rvp::fieldsim::kMaydayFloatsPerTickRover : rvp::fieldsim::kMaydayFloatsPerTickCopter;
    mayday_bytes += 4.0 * floats * static_cast<double>(flight.result.ticks);
    log_bytes += 512.0 * flight.log.stats.sectors_read;  // the sectors the log used on the card
    std::printf("%-28s %s%s  (%zu replays, diagnosis %.2f s; fly+diagnose %.1f s)\n", name.c_str(), d.verdict.c_str(),
                mayday_note.c_str(), d.replays, d.wall_s, wall_s);
  }

  std::printf("\nTable VIII (suite %s, %zu cases; wall time = diagnosis only)\n", suite.c_str(), files.size());
  std::printf("%-5s %-9s %5s %3s %3s %3s %22s %14s %14s\n", "kind", "method", "cases", "TP", "FP", "FN",
              "start err s mean/med", "replays/case", "wall s/case");
  for (const auto& [kind, r] : rows) {
    print_row(kind, "RVPlayer", r);
    if (kind == "s" || kind == "d") print_row(kind, "SS", ss_rows[kind]);
    else std::printf("%-5s %-9s %s\n", kind.c_str(), "SS", "X (cannot analyse this kind)");
    if (kind == "p") print_row(kind, "MAYDAY", mayday_rows[kind]);
    else std::printf("%-5s %-9s %s\n", kind.c_str(), "MAYDAY", "X (cannot analyse this kind)");
  }
  std::printf("\nlog space over the suite: on-board log %.0f KiB; MAYDAY's controller trace (references and\n"
              "states of every controller, every tick, 4-byte floats) %.0f KiB = %.1fx\n",
              log_bytes / 1024.0, mayday_bytes / 1024.0, log_bytes > 0.0 ? mayday_bytes / log_bytes : 0.0);
  return kExitOk;
}

}  // namespace

int run_attack_eval(const std::vector<std::string>& args) { return attack_eval(args); }

}  // namespace rvp::cli
