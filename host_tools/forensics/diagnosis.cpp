#include "host_tools/forensics/diagnosis.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/control/param_table.hpp"
#include "host_tools/replay/replay_executor.hpp"

namespace rvp::forensics {
namespace {

using rvp::core::ParamId;
using rvp::core::ParamTable;
using rvp::replay::ReplayEventKind;
using rvp::replay::ReplayOutcome;
using rvp::replay::ReplayPolicy;
using rvp::replay::SensorSource;

rvp::core::Vehicle vehicle_of(const replay::ReplayInput& in) {
  return in.quad() ? rvp::core::Vehicle::kCopter : rvp::core::Vehicle::kRover;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  std::string s = buf;
  if (s.find('.') == std::string::npos && s.find('e') == std::string::npos && std::fabs(v) < 100.0) s += ".0";
  return s;
}

// The what-if search's events: the recorded parameter updates and the commands issued after the
// mission started (arming). The mission upload, the first AUTO and the arming are the flight plan
// itself: disabling them "avoids" every accident by not flying, and state synchronisation hides
// that from the pre-accident match, so they are not candidates. *index maps candidate -> event.
bool flight_plan_event(const replay::ReplayEvent& e, bool armed_yet) {
  return e.kind != ReplayEventKind::kParamSet && !armed_yet;
}

std::vector<EventCandidate> event_candidates(const replay::ReplayInput& in, std::vector<size_t>* index) {
  ParamTable table(vehicle_of(in));
  std::vector<EventCandidate> out;
  bool armed_yet = false;
  for (size_t k = 0; k < in.events.size(); ++k) {
    const replay::ReplayEvent& e = in.events[k];
    const bool plan = flight_plan_event(e, armed_yet);
    if (e.kind == ReplayEventKind::kArm) armed_yet = true;
    EventCandidate c;
    c.t_s = static_cast<double>(e.t_us) * 1e-6;
    if (e.kind == ReplayEventKind::kParamSet) {
      float old = 0.0f;
      const bool known = table.get(e.name.c_str(), &old) == rvp::Status::kOk;
      c.label = "parameter update " + e.name + " " + (known ? number(old) : std::string("?")) + "→" +
                number(e.value);
      (void)table.set(e.name.c_str(), e.value);
    } else {
      c.label = replay::describe(e);
    }
    if (plan) continue;
    out.push_back(c);
    index->push_back(k);
  }
  return out;
}

ReplayPolicy policy_of(const WhatIfConfig& c, const std::vector<ThresholdCandidate>& th,
                       const std::vector<size_t>& event_index) {
  ReplayPolicy p;
  for (size_t i = 0; i < c.disabled.size(); ++i) {
    if (c.disabled[i] != 0) p.disabled_events.insert(static_cast<int>(event_index[i]));
  }
  for (size_t i = 0; i < th.size(); ++i) {
    if (c.thresholds[i] > th[i].value || c.thresholds[i] < th[i].value) {
      p.thresholds[th[i].name] = static_cast<float>(c.thresholds[i]);
    }
  }
  p.disturbances = c.disturbances;
  return p;
}

double pos_distance(const rvp::core::VehicleState& a, const rvp::core::VehicleState& b) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double d = static_cast<double>(a.pos_ned_m[k]) - static_cast<double>(b.pos_ned_m[k]);
    s += d * d;
  }
  return std::sqrt(s);
}

// e(t) between two replays on the time base of `a` (latest sample of b at or before t).
void error_curve(const ReplayOutcome& a, const ReplayOutcome& b, std::vector<double>* t_s, std::vector<double>* e) {
  size_t j = 0;
  for (const replay::ReplaySample& s : a.trace) {
    while (j + 1 < b.trace.size() && b.trace[j + 1].t_us <= s.t_us) ++j;
    if (b.trace.empty() || b.trace[j].t_us > s.t_us) continue;
    t_s->push_back(static_cast<double>(s.t_us) * 1e-6);
    e->push_back(pos_distance(s.state, b.trace[j].state));
  }
}

void set_source(replay::SensorSources& src, ScgSensor s, SensorSource v) {
  switch (s) {
    case ScgSensor::kGps: src.gps = v; break;
    case ScgSensor::kBaro: src.baro = v; break;
    case ScgSensor::kRangefinder: src.rangefinder = v; break;
    case ScgSensor::kImu: src.imu = v; break;
    case ScgSensor::kCompass: src.mag = v; break;
  }
}

std::string root_cause_line(const Diagnosis& d) {
  std::string line = "root cause: ";
  bool first_set = true;
  for (const RootCauseSolution& s : d.search.minimal) {
    if (!first_set) line += "  OR  ";
    first_set = false;
    bool first = true;
    for (size_t i : s.disabled_events) {
      line += (first ? "" : " + ") + d.events[i].label + " at t=" + number(d.events[i].t_s) + " s";
      first = false;
    }
    for (size_t i : s.changed_thresholds) {
      const ThresholdCandidate& t = d.thresholds[i];
      line += (first ? "" : " + ") + std::string("defective safety-check threshold ") + t.name + "=" +
              number(t.value) + " (accident avoided at " + number(s.thresholds[i]) + ")";
      first = false;
    }
  }
  return line;
}

}  // namespace

const char* kind_name(DiagnosisKind k) {
  switch (k) {
    case DiagnosisKind::kRootCause: return "root_cause";
    case DiagnosisKind::kExternalDisturbance: return "external_disturbance";
    case DiagnosisKind::kSpoofing: return "spoofing";
    case DiagnosisKind::kUnexplained: return "unexplained";
  }
  return "?";
}

std::vector<ThresholdCandidate> safety_thresholds(const replay::ReplayInput& input) {
  static const char* const kQuad[] = {"FS_CRASH_ANGLE", "FS_CRASH_ACCEL", "FS_CRASH_TIME",
                                      "LAND_DET_VZ", "LAND_DET_ACC", "LAND_DET_TIME"};
  static const char* const kRover[] = {"CRASH_ANGLE", "CRASH_BLK_SPD", "CRASH_BLK_THR", "CRASH_BLK_TIME"};
  ParamTable table(vehicle_of(input));
  std::vector<ThresholdCandidate> out;
  auto add = [&](const char* name) {
    ParamId id{};
    if (table.find(name, &id) != rvp::Status::kOk) return;
    const rvp::core::ParamInfo& info = ParamTable::info(id);
    ThresholdCandidate c;
    c.name = name;
    c.default_value = table.default_value(id);
    c.value = table.get(id);
    c.lower = info.min;
    c.upper = info.max;
    for (const replay::ReplayEvent& e : input.events) {
      if (e.kind == ReplayEventKind::kParamSet && e.name == name) c.value = e.value;
    }
    out.push_back(c);
  };
  if (input.quad()) {
    for (const char* n : kQuad) add(n);
  } else {
    for (const char* n : kRover) add(n);
  }
  return out;
}

Diagnosis diagnose(const replay::ReplayInput& input, const DiagnosisOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Diagnosis d;
  d.events = event_candidates(input, &d.event_index);
  d.thresholds = safety_thresholds(input);
  auto report = [&](size_t n, int best, const std::string& phase) {
    if (o.progress) o.progress(n, best, phase);
  };

  d.vanilla = replay::replay_all(input, {ReplayPolicy{}}, o.replay, o.threads).front();
  d.replays = 1;
  d.vanilla_reproduced = d.vanilla.reproduced.value_or(false);
  report(d.replays, -1, "vanilla replay");

  if (d.vanilla_reproduced) {
    // Non-spoofing: the what-if search. Replay outcomes are reduced to verdicts (no traces kept).
    BatchReplayFn batch = [&](const std::vector<WhatIfConfig>& cs) {
      std::vector<ReplayPolicy> ps;
      ps.reserve(cs.size());
      for (const WhatIfConfig& c : cs) ps.push_back(policy_of(c, d.thresholds, d.event_index));
      replay::ReplayOptions ro = o.replay;
      ro.trace_every = 1u << 30;  // verdicts only
      const std::vector<ReplayOutcome> out = replay::replay_all(input, ps, ro, o.threads);
      std::vector<ReplayVerdict> v(out.size());
      for (size_t i = 0; i < out.size(); ++i) {
        v[i].accident = out[i].accident.happened;
        v[i].normal_matched = out[i].normal_matched;
      }
      return v;
    };
    RootCauseOptions ro;
    ro.seed = o.seed;
    ro.max_replays = o.max_replays;
    ro.progress = [&](size_t n, int best, size_t gen) {
      report(1 + n, best, "what-if search, generation " + std::to_string(gen));
    };
    d.search = search_root_cause(d.events, d.thresholds, batch, ro);
    d.replays += d.search.replays;
    if (d.search.verdict == RootCauseVerdict::kRootCause) {
      d.kind = DiagnosisKind::kRootCause;
      d.verdict = root_cause_line(d);
      WhatIfConfig best;
      best.disabled.assign(d.events.size(), 0);
      for (size_t i : d.search.minimal.front().disabled_events) best.disabled[i] = 1;
      best.thresholds = d.search.minimal.front().thresholds;
      d.best_whatif = replay::replay_all(input, {policy_of(best, d.thresholds, d.event_index)}, o.replay, o.threads).front();
      ++d.replays;
    } else if (d.search.verdict == RootCauseVerdict::kExternalDisturbance) {
      d.kind = DiagnosisKind::kExternalDisturbance;
      d.verdict = "root cause: external disturbance (no recorded event or threshold change avoids the "
                  "accident; replaying without the recorded disturbances does)";
    } else {
      d.verdict = "unexplained: no mutation of events, thresholds or disturbances avoids the accident";
    }
  } else {
    // Spoofing analysis along the SCG.
    ReplayPolicy clean;
    clean.state_sync = false;
    const ReplayOutcome clean_run = replay::replay_all(input, {clean}, o.replay, o.threads).front();
    ++d.replays;
    std::map<int, SpoofedSensor> curves;
    SensorCheckFn check = [&](ScgSensor s, const std::vector<ScgReference>&) {
      ReplayPolicy p = clean;
      set_source(p.sensors, s, SensorSource::kRecorded);
      const ReplayOutcome r = replay::replay_all(input, {p}, o.replay, o.threads).front();
      SensorCheck c;
      c.replays = 1;
      error_curve(r, clean_run, &c.t_s, &c.error_curve);
      for (double e : c.error_curve) c.error = std::max(c.error, e);
      c.tolerance = o.check_tolerance_m;
      c.consistent = c.error <= c.tolerance;
      c.evidence = std::string("replay with recorded ") + sensor_name(s) + " vs clean replay: max position error " +
                   number(c.error) + " m (tolerance " + number(c.tolerance) + " m)" +
                   (r.accident.happened ? ", reaches an accident (" + r.accident.kind + ")" : "");
      report(d.replays + 1, -1, std::string("validating ") + sensor_name(s));
      return c;
    };
    d.validation = validate_sensors(input.quad() ? quad_scg() : rover_scg(), check);
    d.replays += d.validation.replays;
    const double t_acc = input.accident.recorded_t_s > 0.0 ? input.accident.recorded_t_s : -1.0;
    for (const ValidationStep& st : d.validation.steps) {
      if (st.check.consistent) continue;
      SpoofedSensor sp;
      sp.sensor = st.sensor;
      sp.analysis = detect_start_time(st.check.t_s, st.check.error_curve, t_acc);
      sp.start_s = sp.analysis.start_s;
      d.spoofed.push_back(std::move(sp));
    }
    for (ScgSensor s : d.validation.unverifiable) d.spoofed.push_back({s, true, std::nullopt, {}});
    if (d.spoofed.empty()) {
      d.kind = DiagnosisKind::kExternalDisturbance;
      d.verdict = "no spoofing: every sensor verified along " + d.validation.path +
                  "; root cause: external disturbance";
    } else {
      d.kind = DiagnosisKind::kSpoofing;
      d.verdict = "root cause: sensor spoofing of";
      for (const SpoofedSensor& s : d.spoofed) {
        d.verdict += std::string(" ") + sensor_name(s.sensor) +
                     (s.conservative ? " (unverifiable, conservatively)"
                                     : (s.start_s ? " from t=" + number(*s.start_s) + " s" : ""));
      }
    }
  }
  d.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return d;
}

ScgSensor scg_sensor_of(rvp::proto::Sensor s) {
  if (s == rvp::proto::SENSOR_GPS) return ScgSensor::kGps;
  if (s == rvp::proto::SENSOR_BARO) return ScgSensor::kBaro;
  if (s == rvp::proto::SENSOR_RANGEFINDER) return ScgSensor::kRangefinder;
  if (s == rvp::proto::SENSOR_COMPASS) return ScgSensor::kCompass;
  return ScgSensor::kImu;  // gyro, accel
}

}  // namespace rvp::forensics
