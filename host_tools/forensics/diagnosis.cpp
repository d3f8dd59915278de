#include "host_tools/forensics/diagnosis.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <initializer_list>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/control/param_table.hpp"
#include "core/control/sensor_calibration.hpp"
#include "host_tools/forensics/side_slip.hpp"
#include "host_tools/forensics/state_replay.hpp"
#include "host_tools/replay/replay_executor.hpp"
#include "host_tools/replay/whatif_semantics.hpp"

namespace rvp::forensics {
namespace {

using rvp::core::ParamId;
using rvp::core::ParamTable;
using rvp::replay::ReplayEventKind;
using rvp::replay::ReplayOutcome;
using rvp::replay::ReplayPolicy;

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
// Likewise the pre-flight sensor calibration (COMPASS_OFS_*, INS_ACCOFFS_* set before arming):
// the vehicle's setup, which the replay's synthesised sensors assume (sensor_synthesiser.hpp), so
// disabling it changes nothing the search could learn from.
bool flight_plan_event(const replay::ReplayEvent& e, bool armed_yet, const ParamTable& table) {
  if (armed_yet) return false;
  if (e.kind != ReplayEventKind::kParamSet) return true;
  ParamId id{};
  return table.find(e.name.c_str(), &id) == rvp::Status::kOk && rvp::core::is_sensor_calibration(id);
}

std::vector<EventCandidate> event_candidates(const replay::ReplayInput& in, std::vector<size_t>* index) {
  ParamTable table(vehicle_of(in));
  std::vector<EventCandidate> out;
  bool armed_yet = false;
  for (size_t k = 0; k < in.events.size(); ++k) {
    const replay::ReplayEvent& e = in.events[k];
    const bool plan = flight_plan_event(e, armed_yet, table);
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
  // What-if semantics: a synchronisation removes the model's accumulated error (the vanilla
  // replay's correction there) but does not put the vehicle back on the recorded path, which
  // would undo the very change being tried (a tampered navigation gain's wide turn is re-imposed
  // at every record).
  p.sync_source = replay::SyncSource::kCorrection;
  return p;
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

// ---- spoofing analysis (paper §IV-B) ----
// Tolerances: what a genuine sensor's intrinsic error reaches against its reference.
constexpr double kAccidentXyTolM = 3.0;    // GPS horizontal noise + motion between readings
constexpr double kAccidentZTolM = 3.0;     // baro / GPS vertical noise near the ground
constexpr double kAccidentWindowS = 0.5;   // readings this close to the accident time
constexpr double kGpsLagMarginS = 0.05;    // receiver latency vs the logged GPS_DELAY_MS, either way
constexpr int kGpsLagSteps = 4;
constexpr double kHeightTolM = 3.0;        // two height sources over the flight
constexpr double kDeadReckonWindowS = 2.0; // IMU dead reckoning from a verified fix
constexpr double kDeadReckonStepS = 0.25;  // a window starts every step
constexpr double kDeadReckonXyTolM = 4.0;
constexpr double kDeadReckonZTolM = 3.0;
constexpr double kCourseMinSpeedMps = 1.5;  // a rover's GPS course is its heading above this
constexpr double kYawTolRad = 20.0 * 3.14159265358979323846 / 180.0;  // compass offset ±6° + gyro yaw drift
constexpr double kGuardS = 1.0;            // an impact accident itself is not compared
// Second-derivative smoothing (start_time.hpp), several scales: a slow ramp (0.03 gauss/s of
// compass offset) needs a long window to stand out of the noise, an onset 2 s before the accident
// (short spoofing) a short one, since the analysis stops a smoothing edge before the accident.
// 0.2 s (one GPS interval: no smoothing of the GPS-rate IMU curves) places a step 1.2 s before an
// impact, which 0.6 s cannot (its edge). It is last: with no onset anywhere, the report plots the
// first scale's analysis (0.6 s).
constexpr double kStartSmoothS[] = {0.6, 1.0, 1.5, 2.0, 0.2};
// An onset is an excursion beyond median + kStartSigma robust sigmas of |surge|; no threshold
// relative to the largest peak: what the spoof does to the vehicle later (a spin, a crash
// manoeuvre) is far larger than its onset and would hide it.
constexpr double kStartSigma = 6.0;
constexpr const char* kNedAxis[3] = {"north", "east", "down"};

using rvp::core::EstimatorSources;

EstimatorSources only(std::initializer_list<ScgSensor> on) {
  EstimatorSources s{false, false, false, false};
  for (ScgSensor x : on) {
    if (x == ScgSensor::kGps) s.gps = true;
    if (x == ScgSensor::kBaro) s.baro = true;
    if (x == ScgSensor::kCompass) s.mag = true;
    if (x == ScgSensor::kRangefinder) s.rangefinder = true;
  }
  return s;
}

double wrap_pi(double a) {
  const double two_pi = 2.0 * 3.14159265358979323846;
  while (a > two_pi / 2.0) a -= two_pi;
  while (a <= -two_pi / 2.0) a += two_pi;
  return a;
}

// One sensor's recorded readings of a fusion state: NED position (GPS) or height (z = down).
struct Reading {
  double t = 0.0;
  double p[3] = {0.0, 0.0, 0.0};
};

class SpoofingAnalysis {
 public:
  explicit SpoofingAnalysis(const replay::ReplayInput& in) : in_(in) {
    t_acc_ = in.accident.recorded_happened.value_or(false) ? in.accident.recorded_t_s : -1.0;
    // An impact is no sensor's business: crashes are compared up to kGuardS before; a deviation
    // or oscillation accident is a state the sensors saw, compared up to its time.
    const bool impact = in.accident.recorded_kind.rfind("crash", 0) == 0 || in.accident.recorded_kind == "collision";
    guard_s_ = impact ? kGuardS : 0.0;
    t_cmp_end_ = t_acc_ >= 0.0 ? t_acc_ - guard_s_ : static_cast<double>(in.t_end_us) * 1e-6;
    gps_delay_s_ = static_cast<double>(calibrated_config(in).gps_delay_s);
    for (const replay::ReplayEvent& e : in.events) {
      if (e.kind == ReplayEventKind::kArm && e.value > 0.5f) { t_arm_ = static_cast<double>(e.t_us) * 1e-6; break; }
    }
  }
  size_t replays = 0;
  double t_cmp_end() const { return t_cmp_end_; }
  double guard_s() const { return guard_s_; }

  SensorCheck check(ScgSensor s, const std::vector<ScgReference>& refs) {
    SensorCheck c;
    double worst = -1.0;
    bool any = false;
    for (const ScgReference& r : refs) {
      SensorCheck one;
      const bool usable = r.accident ? against_accident(s, r.state, &one) : against_sensor(s, r, &one);
      if (!usable) continue;
      c.evidence += (any ? "; " : "") + one.evidence;
      any = true;
      const double ratio = one.tolerance > 0.0 ? one.error / one.tolerance : 0.0;
      if (!one.consistent) c.consistent = false;
      if (ratio > worst) {
        worst = ratio;
        c.error = one.error;
        c.tolerance = one.tolerance;
        c.t_s = std::move(one.t_s);
        c.error_curve = std::move(one.error_curve);
      }
      c.replays += one.replays;
    }
    c.usable = any;
    if (!any) c.evidence = "no usable reference";
    replays += c.replays;
    return c;
  }

  // Replay-error curves between spoofed sensor s and a sensor not shown spoofed that shares a
  // fusion state with it, for the second-derivative analysis (Eq. 7-15), signed and one per axis
  // (a norm or |x| adds kinks of its own where a component crosses zero):
  //  - GPS vs the IMU's own track (Eq. 7-10), north and east: e = d - double integral of b.
  //    The track is the IMU alone from the arming (state_replay.hpp imu_track: gyro attitude).
  //  - IMU vs GPS, one order down: GPS velocity differences vs the IMU's earth-frame acceleration.
  //    The IMU measures the second derivative, so its spoofed offset (a ramp for gradual spoofing)
  //    sits in e itself and its onset is a kink of e, as a GPS drag's is of the position error.
  //  - baro / rangefinder vs the other height sources; compass heading vs the gyro-propagated yaw.
  // The IMU is a usable reference for GPS unless shown spoofed: on the rover nothing else can
  // verify it, and the start time is then stated under the assumption that it is genuine.
  struct Curve {
    std::vector<double> t, e;
    std::string what;  // what e is, for the report: "GPS north - IMU track north"
    std::string unit;  // of e
  };
  std::vector<Curve> start_time_curves(ScgSensor s, const std::vector<ScgSensor>& verified,
                                       const std::vector<ScgSensor>& spoofed) {
    auto has = [&](ScgSensor x) { return std::find(verified.begin(), verified.end(), x) != verified.end(); };
    auto clean = [&](ScgSensor x) { return std::find(spoofed.begin(), spoofed.end(), x) == spoofed.end(); };
    std::vector<Curve> out;
    if (s == ScgSensor::kGps && clean(ScgSensor::kImu)) {
      const std::vector<StateReplaySample> tr = imu_track(in_, sources_without(spoofed), t_cmp_end_);
      ++replays;
      out.resize(2);
      out[0] = {{}, {}, "GPS north - IMU track north", "m"};
      out[1] = {{}, {}, "GPS east - IMU track east", "m"};
      size_t j = 0;
      for (const Reading& g : readings(ScgSensor::kGps)) {
        const double t_true = g.t - gps_delay_s_;  // the fix is that old
        if (!in_span(g.t) || tr.empty() || t_true < tr.front().t_s) continue;
        while (j + 1 < tr.size() && tr[j + 1].t_s <= t_true) ++j;
        for (size_t k = 0; k < 2; ++k) {
          out[k].t.push_back(t_true);
          out[k].e.push_back(g.p[k] - tr[j].pos_ned_m[k]);
        }
      }
    } else if (s == ScgSensor::kImu && has(ScgSensor::kGps)) {
      out = imu_vs_gps_accel(spoofed);
      if (!in_.quad()) out.push_back(course_curve(s, &replays));
    } else if (s == ScgSensor::kCompass && clean(ScgSensor::kImu)) {
      out = field_curves(spoofed);
      if (!in_.quad() && has(ScgSensor::kGps)) out.push_back(course_curve(s, &replays));
    } else if (s == ScgSensor::kBaro || s == ScgSensor::kRangefinder) {
      for (ScgSensor v : {ScgSensor::kBaro, ScgSensor::kGps}) {
        if (v != s && has(v)) { out.push_back(height_curve(s, v)); break; }
      }
      if (clean(ScgSensor::kImu)) out.push_back(height_vs_imu_curve(s, spoofed));
    }
    return out;
  }

 private:
  // The aiding sensors not shown spoofed (the IMU is the filter's input, always on).
  static EstimatorSources sources_without(const std::vector<ScgSensor>& spoofed) {
    EstimatorSources on = only({ScgSensor::kGps, ScgSensor::kBaro, ScgSensor::kCompass, ScgSensor::kRangefinder});
    for (ScgSensor x : spoofed) {
      if (x == ScgSensor::kGps) on.gps = false;
      if (x == ScgSensor::kBaro) on.baro = false;
      if (x == ScgSensor::kCompass) on.mag = false;
      if (x == ScgSensor::kRangefinder) on.rangefinder = false;
    }
    return on;
  }

  // GPS velocity differences vs the mean earth-frame IMU acceleration (the IMU track's: bias
  // frozen at the arming) over the same (delayed) interval, north / east / down; then the GPS
  // velocity vs the track's. A ramp offset (gradual) kinks the first, a step (a short gyro spike
  // leaves a tilt error, i.e. an acceleration step) the second.
  std::vector<Curve> imu_vs_gps_accel(const std::vector<ScgSensor>& spoofed) {
    const std::vector<StateReplaySample> rp = imu_track(in_, sources_without(spoofed), t_cmp_end_);
    ++replays;
    std::vector<Curve> out(6);
    for (size_t i = 0; i < 3; ++i) {
      out[i].what = std::string("GPS velocity change - IMU track acceleration, ") + kNedAxis[i];
      out[i].unit = "m/s^2";
      out[i + 3].what = std::string("GPS velocity - IMU track velocity, ") + kNedAxis[i];
      out[i + 3].unit = "m/s";
    }
    double t_prev = -1.0, v_prev[3] = {0.0, 0.0, 0.0};
    size_t j = 0;
    for (const replay::RawSensorSample& r : in_.raw_sensors) {
      if (!r.has_gps || !r.frame.gps.fresh || !r.frame.gps.has_fix) continue;
      const double t = static_cast<double>(r.t_us) * 1e-6;
      const float* v = r.frame.gps.vel_ned_mps;
      if (t_prev >= 0.0 && in_span(t) && t > t_prev) {
        const double a0 = t_prev - gps_delay_s_, a1 = t - gps_delay_s_;
        double sum[3] = {0.0, 0.0, 0.0};
        size_t n = 0;
        while (j < rp.size() && rp[j].t_s < a0) ++j;
        for (size_t k = j; k < rp.size() && rp[k].t_s < a1; ++k, ++n) {
          for (int i = 0; i < 3; ++i) sum[i] += rp[k].accel_ned_mps2[i];
        }
        if (n > 0) {
          for (size_t i = 0; i < 3; ++i) {
            out[i].t.push_back(0.5 * (a0 + a1));
            out[i].e.push_back((static_cast<double>(v[i]) - v_prev[i]) / (t - t_prev) - sum[i] / static_cast<double>(n));
          }
        }
        if (j < rp.size()) {
          const StateReplaySample& x = rp[std::min(rp.size() - 1, j + n)];  // at the fix's own (delayed) time
          for (size_t i = 0; i < 3; ++i) {
            out[i + 3].t.push_back(a1);
            out[i + 3].e.push_back(static_cast<double>(v[i]) - x.vel_ned_mps[i]);
          }
        }
      }
      t_prev = t;
      for (int i = 0; i < 3; ++i) v_prev[i] = v[i];
    }
    return out;
  }

  // The recorded compass through the attitude of the filter without the compass (gyro-propagated
  // yaw), at every fresh reading: its heading minus that yaw, and the field in NED (north, east,
  // down; the earth's field is constant there, so a spoofed offset shows even while it lies along
  // the field and leaves the heading alone).
  std::vector<Curve> field_curves(const std::vector<ScgSensor>& spoofed) {
    StateReplayOptions o;
    o.sources = sources_without(spoofed);
    o.sources.mag = false;
    o.anchor = o.sources;  // the compass at rest: the gyro's yaw starts at the arming heading
    o.anchor.mag = true;
    o.restrict_from_s = t_arm_;
    o.t_end_s = t_cmp_end_;
    o.sample_every_s = 0.0;
    const std::vector<StateReplaySample> rp = replay_state(in_, o);
    ++replays;
    std::vector<Curve> out(4);
    out[0].what = "compass heading - gyro yaw";
    out[0].unit = "rad";
    for (size_t i = 0; i < 3; ++i) {
      out[i + 1].what = std::string("compass field, ") + kNedAxis[i];
      out[i + 1].unit = "gauss";
    }
    for (const StateReplaySample& x : rp) {
      if (!in_span(x.t_s) || std::isnan(x.mag_heading_rad)) continue;
      const double d = wrap_pi(x.mag_heading_rad - x.euler_rad[2]);
      Curve& c = out[0];
      c.t.push_back(x.t_s);  // unwrapped: a jump of 2 pi is no onset
      c.e.push_back(c.e.empty() ? d : c.e.back() + wrap_pi(d - c.e.back()));
      for (size_t i = 0; i < 3; ++i) {
        out[i + 1].t.push_back(x.t_s);
        out[i + 1].e.push_back(x.mag_ned_ga[i]);
      }
    }
    return out;
  }

  // A rover's yaw source vs its GPS course over ground, signed and unwrapped, at the fixes made
  // faster than kCourseMinSpeedMps (slower, velocity noise turns the course): the IMU's own
  // gyro-integrated yaw (imu_track), or the compass heading through the attitude of the filter
  // without the compass. The course is that of the fix's time less GPS_DELAY. The gyro
  // integrates from the heading at the arming, which only the compass at rest gives (without it
  // the track starts north and carries the arming heading as an error); a compass spoofed after
  // the arming does not reach the track. Fixes where the rover side-slips (side_slip.hpp: the
  // slip measured from the IMU's acceleration against the GPS's) are left out: the course is not
  // the heading there. Adds its replays to *replays (a check's SensorCheck::replays or the
  // start-time curves'): one state replay, plus the side-slip spans' first time.
  Curve course_curve(ScgSensor s, size_t* replays) {
    ++*replays;
    const SideSlipSpans& slip = side_slip(replays);
    std::vector<StateReplaySample> rp;
    if (s == ScgSensor::kImu) {
      rp = imu_track(in_, sources_without({}), t_cmp_end_);
    } else {
      StateReplayOptions o;
      o.sources = only({ScgSensor::kGps});
      o.t_end_s = t_cmp_end_;
      o.sample_every_s = 0.0;
      rp = replay_state(in_, o);
    }
    Curve c;
    c.what = s == ScgSensor::kImu ? "IMU track yaw - GPS course" : "compass heading - GPS course";
    c.unit = "rad";
    size_t j = 0;
    double heading = std::nan("");
    for (const replay::RawSensorSample& r : in_.raw_sensors) {
      if (!r.has_gps || !r.frame.gps.fresh || !r.frame.gps.has_fix) continue;
      const double t = static_cast<double>(r.t_us) * 1e-6 - gps_delay_s_;
      const double vn = r.frame.gps.vel_ned_mps[0], ve = r.frame.gps.vel_ned_mps[1];
      if (!in_span(t) || std::hypot(vn, ve) < kCourseMinSpeedMps || slip.contains(t)) continue;
      for (; j < rp.size() && rp[j].t_s <= t; ++j) {
        const double h = s == ScgSensor::kImu ? rp[j].euler_rad[2] : rp[j].mag_heading_rad;
        if (!std::isnan(h)) heading = h;
      }
      if (std::isnan(heading)) continue;
      const double d = wrap_pi(heading - std::atan2(ve, vn));
      c.t.push_back(t);
      c.e.push_back(c.e.empty() ? d : c.e.back() + wrap_pi(d - c.e.back()));
    }
    return c;
  }

  // The rover's side-slip spans over the compared span (computed once: one IMU-track replay).
  const SideSlipSpans& side_slip(size_t* replays) {
    if (!side_slip_) {
      SideSlipOptions o;
      o.gps_delay_s = gps_delay_s_;
      o.t_from_s = t_arm_;
      o.t_to_s = t_cmp_end_;
      o.min_speed_mps = kCourseMinSpeedMps;
      o.yaw_tol_rad = kYawTolRad;
      side_slip_ = rover_side_slip(in_, imu_track(in_, sources_without({}), t_cmp_end_), o);
      ++*replays;
    }
    return *side_slip_;
  }

  std::string slip_summary() const {
    const SideSlipSpans& sl = *side_slip_;  // course_curve computed it
    if (sl.spans.empty()) {
      return "no slip at the " + std::to_string(sl.measured_fixes) + " fixes accelerating enough to measure it";
    }
    return std::to_string(sl.slipping_fixes) + " fixes left out, slip up to " + number(sl.max_slip_rad) + " rad from t=" +
           number(sl.spans.front().from_s) + " s";
  }

  // Height of s (baro, or the rangefinder tilt-corrected by the filter's attitude) minus v's
  // (baro, or GPS read gps_delay_s_ later: a fix is that old), z down, at s's readings.
  Curve height_curve(ScgSensor s, ScgSensor v) {
    std::vector<StateReplaySample> att;
    if (s == ScgSensor::kRangefinder) {
      StateReplayOptions ro;
      ro.sources = only({v});
      ro.t_end_s = t_cmp_end_;
      att = replay_state(in_, ro);
      ++replays;
    }
    Curve c = height_difference(s, att, readings(v), v == ScgSensor::kGps ? gps_delay_s_ : 0.0);
    c.what = std::string(sensor_name(s)) + " height - " + sensor_name(v) + " height (down)";
    return c;
  }

  // Height of s minus the IMU's own track's (imu_track: no aiding sensor feeds it), z down. The
  // reference when every other height source may share the spoof (baro and rangefinder spoofed
  // together leave only GPS, whose height noise hides a slow ramp's kink); the track's drift
  // (accelerometer bias, tilt) is smooth, so its second derivative is a near-constant baseline.
  Curve height_vs_imu_curve(ScgSensor s, const std::vector<ScgSensor>& spoofed) {
    const std::vector<StateReplaySample> tr = imu_track(in_, sources_without(spoofed), t_cmp_end_);
    ++replays;
    std::vector<Reading> ref;
    ref.reserve(tr.size());
    for (const StateReplaySample& x : tr) {
      Reading r;
      r.t = x.t_s;
      r.p[2] = x.pos_ned_m[2];
      ref.push_back(r);
    }
    Curve c = height_difference(s, tr, ref, 0.0);
    c.what = std::string(sensor_name(s)) + " height - IMU track height (down)";
    return c;
  }

  // s's heights (the rangefinder's tilt-corrected by att's attitude) minus ref's read `lag` later.
  Curve height_difference(ScgSensor s, const std::vector<StateReplaySample>& att, const std::vector<Reading>& ref,
                          double lag) const {
    std::vector<Reading> mine;
    if (s == ScgSensor::kBaro) {
      mine = readings(s);
    } else {
      size_t k = 0;
      for (const replay::RawSensorSample& x : in_.raw_sensors) {
        if (!x.has_range || !x.frame.range.fresh || !x.frame.range.healthy || att.empty()) continue;
        Reading m;
        m.t = static_cast<double>(x.t_us) * 1e-6;
        while (k + 1 < att.size() && att[k + 1].t_s <= m.t) ++k;
        m.p[2] = -static_cast<double>(x.frame.range.dist_m) * std::cos(att[k].euler_rad[0]) * std::cos(att[k].euler_rad[1]);
        mine.push_back(m);
      }
    }
    Curve c;
    c.unit = "m";
    size_t j = 0;
    for (const Reading& m : mine) {
      double p[3];
      if (!in_span(m.t) || !at(ref, m.t + lag, &j, p)) continue;
      c.t.push_back(m.t);
      c.e.push_back(m.p[2] - p[2]);
    }
    return c;
  }

  // GPS position, baro height (z = -alt) or rangefinder height (z = -range, uncorrected).
  std::vector<Reading> readings(ScgSensor s) const {
    std::vector<Reading> out;
    for (const replay::RawSensorSample& r : in_.raw_sensors) {
      Reading x;
      x.t = static_cast<double>(r.t_us) * 1e-6;
      if (s == ScgSensor::kGps && r.has_gps && r.frame.gps.fresh && r.frame.gps.has_fix) {
        for (int i = 0; i < 3; ++i) x.p[i] = r.frame.gps.pos_ned_m[i];
      } else if (s == ScgSensor::kBaro && r.has_baro && r.frame.baro.fresh) {
        x.p[2] = -static_cast<double>(r.frame.baro.alt_m);
      } else {
        continue;
      }
      out.push_back(x);
    }
    return out;
  }

  // Linear interpolation of readings at t (false outside their span).
  static bool at(const std::vector<Reading>& r, double t, size_t* j, double out[3]) {
    if (r.empty() || t < r.front().t || t > r.back().t) return false;
    while (*j + 1 < r.size() && r[*j + 1].t < t) ++*j;
    const Reading& a = r[*j];
    const Reading& b = *j + 1 < r.size() ? r[*j + 1] : a;
    const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
    for (int i = 0; i < 3; ++i) out[i] = a.p[i] + f * (b.p[i] - a.p[i]);
    return true;
  }

  bool in_span(double t) const { return t >= t_arm_ && t <= t_cmp_end_; }

  // A replay's position vs a verified sensor's readings (xy or z), over the compared span.
  void compare(const std::vector<StateReplaySample>& rp, const std::vector<Reading>& ref, bool xy,
               std::vector<double>* t, std::vector<double>* e) const {
    size_t j = 0;
    for (const StateReplaySample& x : rp) {
      double p[3];
      if (!in_span(x.t_s) || !at(ref, x.t_s, &j, p)) continue;
      t->push_back(x.t_s);
      e->push_back(xy ? std::hypot(x.pos_ned_m[0] - p[0], x.pos_ned_m[1] - p[1]) : std::fabs(x.pos_ned_m[2] - p[2]));
    }
  }

  // Height readings of one sensor vs another's (interpolated), at the first one's times.
  void reading_curve(const std::vector<Reading>& a, const std::vector<Reading>& b, std::vector<double>* t,
                     std::vector<double>* e) const {
    size_t j = 0;
    for (const Reading& x : a) {
      double p[3];
      if (!in_span(x.t) || !at(b, x.t, &j, p)) continue;
      t->push_back(x.t);
      e->push_back(std::fabs(x.p[2] - p[2]));
    }
  }

  // Compass-fused yaw vs gyro-only yaw (the filter with the compass vs without it from the
  // arming on: the gyro's yaw starts from the compass heading at rest, not from north): two
  // replays.
  void yaw_curve(std::vector<double>* t, std::vector<double>* e) {
    StateReplayOptions oa, ob;
    oa.sources = only({ScgSensor::kCompass});
    ob.sources = only({});
    ob.anchor = oa.sources;
    ob.restrict_from_s = t_arm_;
    oa.t_end_s = ob.t_end_s = t_cmp_end_;
    const std::vector<StateReplaySample> ra = replay_state(in_, oa), rb = replay_state(in_, ob);
    for (size_t i = 0; i < ra.size() && i < rb.size(); ++i) {
      if (!in_span(ra[i].t_s)) continue;
      t->push_back(ra[i].t_s);
      e->push_back(std::fabs(wrap_pi(ra[i].euler_rad[2] - rb[i].euler_rad[2])));
    }
  }

  // The recorded readings of s near the accident time vs the genuine accident state.
  bool against_accident(ScgSensor s, const std::string& state, SensorCheck* c) const {
    if (!in_.accident.genuine_pos_ned_m || t_acc_ < 0.0) return false;
    const std::array<double, 3>& g = *in_.accident.genuine_pos_ned_m;
    const bool xy = state == "pos_xy";
    if (s != ScgSensor::kGps && !(s == ScgSensor::kBaro && !xy) && !(s == ScgSensor::kRangefinder && !xy)) {
      return false;  // IMU / compass: no direct reading of the accident state
    }
    double best = -1.0;
    for (const replay::RawSensorSample& r : in_.raw_sensors) {
      const double t = static_cast<double>(r.t_us) * 1e-6;
      if (t < t_acc_ - kAccidentWindowS || t > t_acc_ + kAccidentWindowS) continue;
      double err = -1.0;
      if (s == ScgSensor::kGps && r.has_gps && r.frame.gps.has_fix) {
        err = gps_vs_accident(r.frame.gps, t_acc_ - t, g, xy);
      } else if (s == ScgSensor::kBaro && r.has_baro) {
        err = std::fabs(static_cast<double>(r.frame.baro.alt_m) + g[2]);
      } else if (s == ScgSensor::kRangefinder && r.has_range && r.frame.range.healthy) {
        err = std::fabs(static_cast<double>(r.frame.range.dist_m) + g[2]);
      }
      if (err >= 0.0 && (best < 0.0 || err < best)) best = err;
    }
    if (best < 0.0) return false;
    c->error = best;
    c->tolerance = xy ? kAccidentXyTolM : kAccidentZTolM;
    c->consistent = best <= c->tolerance;
    c->evidence = std::string("recorded ") + sensor_name(s) + " vs genuine accident " + state + ": " + number(best) +
                  " m (tolerance " + number(c->tolerance) + " m)";
    return true;
  }

  // A GPS fix dt before the accident vs the genuine accident position: the fix moved on by its
  // own velocity to the accident time. A receiver reports a position some latency old: the
  // vehicle's GPS_DELAY_MS (gps_delay_s_, logged), which a fast vehicle covers in metres. The
  // fix is compared at the best lag within kGpsLagMarginS of it (the receiver's latency is known
  // only to that), so the search widens the accident tolerance by at most kGpsLagMarginS x the
  // speed. The velocity is the receiver's own; a consistent spoofer shifts it too, so this does
  // not move a spoofed fix back onto the genuine track.
  double gps_vs_accident(const rvp::core::GpsSample& gps, double dt, const std::array<double, 3>& g, bool xy) const {
    double best = -1.0;
    for (int k = 0; k <= kGpsLagSteps; ++k) {
      const double lead = dt + gps_delay_s_ + kGpsLagMarginS * (2.0 * k / kGpsLagSteps - 1.0);
      double p[3];
      for (int i = 0; i < 3; ++i) p[i] = static_cast<double>(gps.pos_ned_m[i]) + static_cast<double>(gps.vel_ned_mps[i]) * lead;
      const double e = xy ? std::hypot(p[0] - g[0], p[1] - g[1]) : std::fabs(p[2] - g[2]);
      if (best < 0.0 || e < best) best = e;
    }
    return best;
  }

  // The data path of s alone vs the verified reference's on their shared fusion state.
  bool against_sensor(ScgSensor s, const ScgReference& r, SensorCheck* c) {
    const ScgSensor v = r.sensor;
    const bool pos = r.state == "pos_xy" || r.state == "pos_z";
    const bool xy = r.state == "pos_xy";
    std::string what;
    if (s == ScgSensor::kImu && pos && (v == ScgSensor::kGps || v == ScgSensor::kBaro)) {
      // Dead reckoning with the IMU alone for kDeadReckonWindowS from the v-fused state, vs v's
      // readings at the window's end.
      const std::vector<StateReplaySample> w =
          windowed_replay(in_, only({v}), only({}), kDeadReckonWindowS, kDeadReckonStepS, t_cmp_end_);
      c->replays = 1;  // one filter replay, forked into w.size() windows
      compare(w, readings(v), xy, &c->t_s, &c->error_curve);
      c->tolerance = xy ? kDeadReckonXyTolM : kDeadReckonZTolM;
      what = "IMU-only dead reckoning (" + std::to_string(w.size()) + " windows of " + number(kDeadReckonWindowS) +
             " s from the " + sensor_name(v) + "-fused state) vs " + sensor_name(v) + " readings on " + r.state;
    } else if (r.state == "yaw" && v == ScgSensor::kGps && (s == ScgSensor::kImu || s == ScgSensor::kCompass)) {
      c->replays = 0;
      const Curve cc = course_curve(s, &c->replays);
      c->t_s = cc.t;
      for (double x : cc.e) c->error_curve.push_back(std::fabs(x));
      c->tolerance = kYawTolRad;
      what = std::string(s == ScgSensor::kImu ? "gyro-integrated yaw" : "compass heading") +
             " vs GPS course over ground (moving, not side-slipping: " + slip_summary() + "), rad";
    } else if (s == ScgSensor::kCompass && r.state == "yaw" && v == ScgSensor::kImu) {
      yaw_curve(&c->t_s, &c->error_curve);
      c->replays = 2;
      c->tolerance = kYawTolRad;
      what = "compass-fused vs IMU-only (gyro) yaw, rad";
    } else if (r.state == "pos_z" && (s == ScgSensor::kGps || s == ScgSensor::kBaro) &&
               (v == ScgSensor::kGps || v == ScgSensor::kBaro)) {
      reading_curve(readings(s), readings(v), &c->t_s, &c->error_curve);
      c->tolerance = kHeightTolM;
      what = std::string("recorded ") + sensor_name(s) + " vs " + sensor_name(v) + " height";
    } else if (s == ScgSensor::kRangefinder && r.state == "pos_z" && (v == ScgSensor::kGps || v == ScgSensor::kBaro)) {
      // The recorded range, tilt-corrected by the v-fused filter's attitude, vs v's height
      // readings (flat ground at home altitude).
      StateReplayOptions ro;
      ro.sources = only({v});
      ro.t_end_s = t_cmp_end_;
      ro.sample_every_s = 0.0;
      const std::vector<StateReplaySample> att = replay_state(in_, ro);
      c->replays = 1;
      const std::vector<Reading> ref = readings(v);
      size_t j = 0, k = 0;
      for (const replay::RawSensorSample& x : in_.raw_sensors) {
        if (!x.has_range || !x.frame.range.fresh || !x.frame.range.healthy) continue;
        const double t = static_cast<double>(x.t_us) * 1e-6;
        double p[3];
        if (!in_span(t) || att.empty() || !at(ref, t, &j, p)) continue;
        while (k + 1 < att.size() && att[k + 1].t_s <= t) ++k;
        const double h = static_cast<double>(x.frame.range.dist_m) * std::cos(att[k].euler_rad[0]) *
                         std::cos(att[k].euler_rad[1]);
        c->t_s.push_back(t);
        c->error_curve.push_back(std::fabs(h + p[2]));
      }
      c->tolerance = kHeightTolM;
      what = std::string("recorded rangefinder height vs ") + sensor_name(v) + " height";
    } else {
      return false;
    }
    if (c->t_s.empty()) return false;
    c->error = *std::max_element(c->error_curve.begin(), c->error_curve.end());
    c->consistent = c->error <= c->tolerance;
    c->evidence = what + ": max error " + number(c->error) + " (tolerance " + number(c->tolerance) + ")";
    return true;
  }

  const replay::ReplayInput& in_;
  double t_acc_ = -1.0;
  double t_cmp_end_ = 0.0;
  double guard_s_ = 0.0;
  double t_arm_ = 0.0;
  double gps_delay_s_ = 0.0;  // the logged GPS_DELAY_MS, as the vehicle's filter
  std::optional<SideSlipSpans> side_slip_;
};

// The start-time analysis of a replay error curve that ends at the compared span's end.
StartTimeOptions start_options(double guard_s, double smooth_s) {
  StartTimeOptions o;
  o.smooth_s = smooth_s;
  o.k_sigma = kStartSigma;
  o.rel_peak = 0.0;
  o.guard_s = guard_s;
  return o;
}

// A clean-log verdict rests on every sensor passing its check; one left unverifiable (no genuine
// accident position to start from, or no verified reference) is named, so the verdict does not
// read as if it had been checked.
std::string unverified_note(const ValidationResult& v) {
  if (v.unverifiable.empty()) return "";
  std::string s = " (not checked for spoofing, unverifiable:";
  for (ScgSensor x : v.unverifiable) s += std::string(" ") + sensor_name(x);
  return s + ")";
}

}  // namespace

const char* kind_name(DiagnosisKind k) {
  switch (k) {
    case DiagnosisKind::kRootCause: return "root_cause";
    case DiagnosisKind::kExternalDisturbance: return "external_disturbance";
    case DiagnosisKind::kSpoofing: return "spoofing";
    case DiagnosisKind::kUnexplained: return "unexplained";
    case DiagnosisKind::kNoAccident: return "no_accident";
    case DiagnosisKind::kNoAccidentRecord: return "no_accident_record";
  }
  return "?";
}

std::vector<ThresholdCandidate> safety_thresholds(const replay::ReplayInput& input) {
  static const char* const kQuad[] = {"FS_CRASH_ANGLE", "FS_CRASH_ACCEL", "FS_CRASH_TIME",
                                      "LAND_DET_VZ", "LAND_DET_THR", "LAND_DET_ACC", "LAND_DET_TIME"};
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
    c.trip_time = std::string(name) == "FS_CRASH_TIME" || std::string(name) == "CRASH_BLK_TIME";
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

  // Gradual validation along the SCG (state-computation replays over the recorded readings,
  // state_replay.hpp; each check compares only the fusion state its references share) runs
  // whatever the vanilla replay did: a spoofed sensor whose effect the log records consistently
  // (a rover's compass or gyro: the recorded position stays genuine, so the vanilla replay
  // reproduces the deviation) would otherwise be searched for as a tampered event or threshold.
  // A reproduced accident with every sensor consistent is the non-spoofing case.
  SpoofingAnalysis sa(input);
  SensorCheckFn check = [&](ScgSensor s, const std::vector<ScgReference>& refs) {
    SensorCheck c = sa.check(s, refs);
    report(d.replays + sa.replays, -1, std::string("validating ") + sensor_name(s));
    return c;
  };
  d.validation = validate_sensors(input.quad() ? quad_scg() : rover_scg(), check);
  d.replays += sa.replays;
  const size_t validation_replays = sa.replays;

  const bool no_accident = !input.accident.recorded_happened.value_or(true);
  if (!input.accident.recorded_happened.has_value() && d.validation.spoofed.empty()) {
    // Every sensor is unverifiable for want of a reference, which is no evidence of spoofing,
    // and "reproduced" has nothing to compare with.
    d.kind = DiagnosisKind::kNoAccidentRecord;
    d.verdict = "no verdict: no accident record (give --accident accident.json: when, what kind, and the "
                "genuine position measured on site), so no sensor can be checked and no replay judged; "
                "the vanilla replay " +
                (d.vanilla.accident.happened
                     ? "met " + d.vanilla.accident.kind + " at t=" + number(d.vanilla.accident.t_s) + " s"
                     : std::string("met no accident"));
  } else if (no_accident && d.validation.spoofed.empty()) {
    // Sensors left unverifiable here lack the accident's genuine state as a reference, which is
    // no evidence of spoofing.
    d.kind = DiagnosisKind::kNoAccident;
    d.verdict = "no accident: the recording ends without meeting its accident definition and no sensor is "
                "shown spoofed (nothing for the what-if search to avoid)";
  } else if (d.vanilla_reproduced && d.validation.spoofed.empty()) {
    // Non-spoofing: the what-if search. Replay outcomes are reduced to verdicts (no traces kept).
    // What-ifs synchronise by the vanilla replay's corrections, under the what-if semantics that
    // replay() applies (replay/whatif_semantics.hpp).
    const std::vector<replay::SyncCorrection>& corrections = d.vanilla.corrections;
    BatchReplayFn batch = [&](const std::vector<WhatIfConfig>& cs) {
      std::vector<ReplayPolicy> ps;
      ps.reserve(cs.size());
      for (const WhatIfConfig& c : cs) ps.push_back(policy_of(c, d.thresholds, d.event_index));
      replay::ReplayOptions ro = o.replay;
      ro.trace_every = 1u << 30;  // verdicts only
      ro.corrections = &corrections;
      ro.extra_s = std::max(ro.extra_s, kWhatIfHorizon_s);
      const std::vector<ReplayOutcome> out = replay::replay_all(input, ps, ro, o.threads);
      std::vector<ReplayVerdict> v(out.size());
      for (size_t i = 0; i < out.size(); ++i) {
        v[i].accident = out[i].accident.happened;
        v[i].normal_matched = out[i].normal_matched;
        v[i].check_trip_s = out[i].check_trip_s;
      }
      return v;
    };
    RootCauseOptions ro;
    ro.seed = o.seed;
    ro.max_replays = o.max_replays;
    ro.accident_t_s = input.accident.recorded_t_s;  // reproduced: the recorded accident happened
    // A changed threshold's check may trip that much (plus its own trip time) before the
    // recorded time and still count as acting at the accident.
    ro.detection_latency_s = replay::accident_confirmation_s(input.accident);
    ro.progress = [&](size_t n, int best, size_t gen) {
      report(d.replays + n, best, "what-if search, generation " + std::to_string(gen));  // after the validation's
    };
    d.search = search_root_cause(d.events, d.thresholds, batch, ro);
    d.replays += d.search.replays;
    if (d.search.verdict == RootCauseVerdict::kRootCause) {
      d.kind = DiagnosisKind::kRootCause;
      d.verdict = root_cause_line(d) + unverified_note(d.validation);
      WhatIfConfig best;
      best.disabled.assign(d.events.size(), 0);
      for (size_t i : d.search.minimal.front().disabled_events) best.disabled[i] = 1;
      best.thresholds = d.search.minimal.front().thresholds;
      replay::ReplayOptions bo = o.replay;  // the search's semantics, with the whole trace
      bo.corrections = &corrections;
      bo.extra_s = std::max(bo.extra_s, kWhatIfHorizon_s);
      d.best_whatif = replay::replay_all(input, {policy_of(best, d.thresholds, d.event_index)}, bo, o.threads).front();
      ++d.replays;
    } else if (d.search.verdict == RootCauseVerdict::kExternalDisturbance) {
      d.kind = DiagnosisKind::kExternalDisturbance;
      d.verdict = "root cause: external disturbance (no recorded event or threshold change avoids the "
                  "accident; replaying without the recorded disturbances does)" +
                  unverified_note(d.validation);
    } else {
      d.verdict = "unexplained: no mutation of events, thresholds or disturbances avoids the accident" +
                  unverified_note(d.validation);
    }
  } else {
    for (const ValidationStep& st : d.validation.steps) {
      if (st.check.consistent) continue;
      SpoofedSensor sp;
      sp.sensor = st.sensor;
      // Each curve's onset at each smoothing (each significant against that curve's own noise);
      // the spoofing began no later than the first of them.
      for (const auto& c : sa.start_time_curves(st.sensor, d.validation.verified, d.validation.spoofed)) {
        for (double smooth_s : kStartSmoothS) {
          StartTimeAnalysis a = detect_start_time(c.t, c.e, sa.t_cmp_end() + sa.guard_s(), start_options(sa.guard_s(), smooth_s));
          const bool earlier = a.start_s && (!sp.analysis.start_s || *a.start_s < *sp.analysis.start_s);
          if (sp.analysis.t_s.empty() || earlier) {
            sp.analysis = std::move(a);
            sp.curve = c.what;
            sp.curve_unit = c.unit;
            sp.smooth_s = smooth_s;
          }
        }
      }
      sp.start_s = sp.analysis.start_s;
      d.spoofed.push_back(std::move(sp));
    }
    d.replays += sa.replays - validation_replays;  // the start-time curves'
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
