// ArduPilot DataFlash -> ImportedFlight (see ardupilot_import.hpp).
#include "host_tools/importers/ardupilot_import.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

#include "host_tools/importers/ardupilot_ticks.hpp"
#include "host_tools/importers/import_text.hpp"
#include "host_tools/importers/tick_grid.hpp"
#include "host_tools/importers/timeline.hpp"

namespace rvp::importers {

namespace core = rvp::core;

namespace {

using ParamValues = std::map<std::string, float>;

// The first value logged for every name: the boot dump, the table the flight started with.
ParamValues first_values(const ArdupilotStreams& s) {
  ParamValues v;
  for (const ApParm& p : s.parm) v.emplace(p.name, p.value);
  return v;
}

ImportedVehicle detect_vehicle(const ArdupilotStreams& s, const ArdupilotImportOptions& opt,
                               std::vector<std::string>& warnings) {
  const bool says_rover =
      s.firmware.find("ArduRover") != std::string::npos || s.firmware.find("APMrover2") != std::string::npos;
  const bool says_copter = s.firmware.find("ArduCopter") != std::string::npos;
  if (opt.rover) {
    if (says_copter) warnings.push_back("--rover given, but the log's firmware is '" + s.firmware + "'");
    return ImportedVehicle::kRover;
  }
  if (says_rover) return ImportedVehicle::kRover;
  if (!says_copter) {
    warnings.push_back(s.firmware.empty() ? "no firmware string (MSG/VER) in the log: imported as a quad (--rover for a rover)"
                                          : "firmware '" + s.firmware + "' is neither ArduCopter nor ArduRover: imported as a quad");
  }
  return ImportedVehicle::kQuad;
}

// ArduPilot builds one firmware per kind of vehicle and names it in the string it logs at boot.
LoggedVehicle logged_vehicle_of(const std::string& firmware) {
  struct Name {
    const char* firmware;
    LoggedKind kind;
    const char* is;
  };
  static const Name kNames[] = {
      {"ArduCopter", LoggedKind::kMulticopter, "a copter"}, {"ArduRover", LoggedKind::kRover, "a rover"},
      {"APMrover2", LoggedKind::kRover, "a rover"},         {"ArduPlane", LoggedKind::kOther, "a plane"},
      {"ArduSub", LoggedKind::kOther, "a submarine"},       {"Blimp", LoggedKind::kOther, "a blimp"},
      {"AntennaTracker", LoggedKind::kOther, "an antenna tracker"}};
  for (const Name& n : kNames) {
    if (firmware.find(n.firmware) != std::string::npos) return {n.kind, n.is, "firmware '" + firmware + "'"};
  }
  return {};
}

LocalFrame choose_origin(const ArdupilotStreams& s, std::vector<std::string>& warnings) {
  if (s.ekf_origin.known) return {s.ekf_origin.lat_deg, s.ekf_origin.lng_deg, s.ekf_origin.alt_m};
  for (const ApGps& g : s.gps) {
    if (g.status >= 3) {
      warnings.push_back("no ORGN (EKF origin) message: GPS and mission positions are NED from the first GPS 3D fix, "
                         "the EKF's own origin may differ by metres");
      return {g.lat_deg, g.lng_deg, g.alt_m};
    }
  }
  if (!s.gps.empty() || !s.cmd.empty()) {
    warnings.push_back("no ORGN message and no GPS 3D fix: GPS and mission positions are NED from lat 0, lng 0");
  }
  return {};
}

float param_or(const ParamValues& p, const std::string& name, float fallback, bool* defaulted) {
  const auto it = p.find(name);
  if (it == p.end() || std::fabs(it->second) < 0.5f) {  // 0: unset
    *defaulted = true;
    return fallback;
  }
  return it->second;
}

PwmChannel servo_channel(const ParamValues& p, int n, std::vector<std::string>& warnings) {
  const std::string pre = "SERVO" + std::to_string(n) + "_";
  bool def = false;
  PwmChannel c;
  c.min_us = param_or(p, pre + "MIN", 1100.0f, &def);
  c.trim_us = param_or(p, pre + "TRIM", 1500.0f, &def);
  c.max_us = param_or(p, pre + "MAX", 1900.0f, &def);
  const auto rev = p.find(pre + "REVERSED");
  c.reversed = rev != p.end() && std::fabs(rev->second) >= 0.5f;
  if (def) warnings.push_back(pre + "MIN/TRIM/MAX not all in the log: 1100/1500/1900 us assumed for those missing");
  return c;
}

std::string us_text(float a, float b) {
  char range[48];
  std::snprintf(range, sizeof range, "%g/%g us", static_cast<double>(a), static_cast<double>(b));
  return range;
}

// ArduCopter drives its motors over MOT_PWM_MIN..MAX only when both are set and make a range;
// otherwise over the throttle channel's RC range, both ends from there (not mixed with MOT_PWM).
PwmScaling pwm_scaling(const ParamValues& p, ImportedVehicle v, std::vector<std::string>& warnings) {
  PwmScaling s;
  if (v == ImportedVehicle::kRover) {
    s.steering = servo_channel(p, 1, warnings);
    s.throttle = servo_channel(p, 3, warnings);
    return s;
  }
  const auto value = [&p](const std::string& name, float* out) {
    const auto it = p.find(name);
    if (it == p.end() || !std::isfinite(it->second)) return false;
    *out = it->second;
    return true;
  };
  float mot_min = 0.0f, mot_max = 0.0f;
  value("MOT_PWM_MIN", &mot_min);
  value("MOT_PWM_MAX", &mot_max);
  if (mot_min > 0.0f && mot_max > 0.0f && mot_max > mot_min) {
    s.mot_min_us = mot_min;
    s.mot_max_us = mot_max;
    return s;
  }
  constexpr int kDefaultThrottleChannel = 3;  // RCMAP_THROTTLE's default
  constexpr int kRcChannels = 16;
  std::vector<std::string> assumed;
  float mapped = 0.0f;
  int ch = kDefaultThrottleChannel;
  if (!value("RCMAP_THROTTLE", &mapped)) {
    assumed.push_back("RCMAP_THROTTLE not in the log: channel 3 assumed");
  } else if (mapped >= 1.0f && mapped <= static_cast<float>(kRcChannels)) {
    ch = static_cast<int>(std::lround(mapped));
  } else {
    assumed.push_back("RCMAP_THROTTLE " + number_text(mapped) + " is no RC channel: channel 3 assumed");
  }
  const std::string rc = "RC" + std::to_string(ch) + "_";
  constexpr float kRcMinDefault = 1100.0f, kRcMaxDefault = 1900.0f;  // RCn_MIN/MAX defaults
  float rc_min = 0.0f, rc_max = 0.0f;
  const bool have_min = value(rc + "MIN", &rc_min), have_max = value(rc + "MAX", &rc_max);
  if (!have_min || !have_max || !(rc_max > rc_min)) {
    const std::string why = have_min && have_max ? us_text(rc_min, rc_max) + " no range" : "not both in the log";
    assumed.push_back(rc + "MIN/MAX " + why + ": the RC defaults " + us_text(kRcMinDefault, kRcMaxDefault) + " assumed");
    rc_min = kRcMinDefault;
    rc_max = kRcMaxDefault;
  }
  s.mot_min_us = rc_min;
  s.mot_max_us = rc_max;
  if (!assumed.empty()) {
    std::string w = "MOT_PWM_MIN/MAX unset or no range, so motors are normalised with the throttle channel's " + rc +
                    "MIN/MAX as ArduCopter does";
    for (const std::string& a : assumed) w += "; " + a;
    warnings.push_back(w);
  }
  return s;
}

void damage_warnings(const dataflash::ReadStats& r, std::vector<std::string>& w) {
  if (r.garbage_runs > 0) {
    w.push_back(std::to_string(r.garbage_bytes) + " bytes in " + std::to_string(r.garbage_runs) +
                " stretches were not DataFlash messages and were skipped (first at offset " +
                std::to_string(r.first_garbage_offset) + ")");
  }
  if (r.messages_before_garbage > 0) {
    w.push_back(std::to_string(r.messages_before_garbage) + " messages right before garbage were skipped with it (the first: " +
                r.first_message_before_garbage_name + " at offset " + std::to_string(r.first_message_before_garbage_offset) +
                "): with no checksum, the damage may have begun inside them");
  }
  if (r.unknown_type_headers > 0) {
    w.push_back(std::to_string(r.unknown_type_headers) + " message headers of types no FMT defines were skipped");
  }
  if (r.bad_length_messages > 0) {
    w.push_back(std::to_string(r.bad_length_messages) +
                " messages of a FMT whose length disagrees with its format were skipped");
  }
  if (r.torn_tail_bytes > 0) {
    w.push_back("the last message is torn (" + std::to_string(r.torn_tail_bytes) + " bytes at the end): skipped");
  }
}

void stream_warnings(const ArdupilotStreams& s, const TickBuildStats& ts, std::vector<std::string>& w) {
  if (s.kf.empty()) {
    w.push_back(s.pos.empty() ? "no XKF1/NKF1/POS: the estimate's position is zero"
                              : "no XKF1/NKF1 (EKF) messages: estimate position from POS, velocity from GPS");
  }
  if (s.att_deg.empty()) w.push_back("no ATT messages: the estimate's attitude is zero");
  if (s.rcou.empty()) w.push_back("no RCOU messages: motor commands are zero");
  if (!s.gps.empty() && s.gpa_hacc.empty()) w.push_back("no GPA messages: GPS horizontal accuracy is HDop in metres");
  if (ts.coalesced_samples > 0) {
    w.push_back(std::to_string(ts.coalesced_samples) +
                " slow-sensor samples arrived within one tick of a later one: only the later is kept");
  }
  if (s.messages_without_time > 0) {
    w.push_back(std::to_string(s.messages_without_time) + " messages without TimeUS/TimeMS took the time before them");
  }
  uint64_t unmapped = 0;
  for (const auto& [name, n] : s.unmapped) unmapped += n;
  if (unmapped > 0) {
    w.push_back(std::to_string(unmapped) + " messages of " + std::to_string(s.unmapped.size()) +
                " kinds are not mapped (listed in the import report)");
  }
}

// After the timeline cut, a sample may still step back by less than a jump (written out of
// order, or a low bit of its TimeUS damaged): the resampling walks every stream forward in time.
// One that steps back from the sample kept before it is dropped; so is one that the next sample
// steps back from while that next one goes on from the kept one - it is ahead of both neighbours,
// and dropping it keeps the samples after it, which would all be "back in time" from it.
template <typename T>
uint64_t keep_monotonic(std::vector<T>& v) {
  const size_t before = v.size();
  size_t out = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const bool back = out > 0 && v[i].t_us < v[out - 1].t_us;
    const bool ahead =
        i + 1 < v.size() && v[i + 1].t_us < v[i].t_us && (out == 0 || v[i + 1].t_us >= v[out - 1].t_us);
    if (!back && !ahead) v[out++] = v[i];
  }
  v.resize(out);
  return before - out;
}

struct TimelineDrops {
  uint64_t off_timeline = 0, out_of_order = 0;
  std::string where;  // "IMU 1 (the first at TimeUS 281514.957 s), GPS 2 (...)"
};

// The samples off the stream's timeline (timeline.hpp: a damaged TimeUS) are dropped first, so
// that one sample far ahead no longer makes every later one "go back in time".
template <typename T>
void keep_on_timeline(std::vector<T>& v, const char* name, TimelineDrops* d) {
  const TimelineCut cut = cut_to_timeline(v.size(), [&](size_t i) { return v[i].t_us; });
  if (cut.dropped > 0) {
    d->off_timeline += cut.dropped;
    d->where += std::string(d->where.empty() ? "" : ", ") + name + " " + std::to_string(cut.dropped) +
                " (the first at TimeUS " + seconds_text(v[cut.first_dropped].t_us) + ")";
    size_t out = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      if (cut.keep[i]) v[out++] = v[i];
    }
    v.resize(out);
  }
  d->out_of_order += keep_monotonic(v);
}

void keep_streams_on_timeline(ArdupilotStreams& s, std::vector<std::string>& w) {
  TimelineDrops d;
  keep_on_timeline(s.imu, "IMU", &d);
  keep_on_timeline(s.gps, "GPS", &d);
  keep_on_timeline(s.baro_alt_m, "BARO", &d);
  keep_on_timeline(s.range_m, "RFND", &d);
  keep_on_timeline(s.mag_ga, "MAG", &d);
  keep_on_timeline(s.att_deg, "ATT", &d);
  keep_on_timeline(s.gpa_hacc, "GPA", &d);
  keep_on_timeline(s.kf, s.kf_source.empty() ? "XKF1" : s.kf_source.c_str(), &d);
  keep_on_timeline(s.pos, "POS", &d);
  keep_on_timeline(s.rcou, "RCOU", &d);
  if (d.off_timeline > 0) {
    w.push_back(std::to_string(d.off_timeline) +
                " sensor/estimate/output samples had a TimeUS off their stream's timeline (a jump away from the "
                "samples around them, which go on without them: a damaged time) and were dropped: " + d.where);
  }
  if (d.out_of_order > 0) {
    w.push_back(std::to_string(d.out_of_order) +
                " sensor/estimate/output samples went back in time (or ahead of both neighbours) and were dropped");
  }
}

// The ticks cover the IMU's span less its gaps (tick_grid.hpp): that is what must fit in memory;
// and the whole span, gaps included, is what a replay of the import must cover.
void check_span(const ArdupilotStreams& s, const std::string& name, const ArdupilotImportOptions& opt) {
  std::string why =
      span_too_long(s.imu.size(), [&](size_t i) { return s.imu[i].t_us; }, opt.max_duration_s, "IMU", "TimeUS");
  if (why.empty()) {
    why = timeline_span_too_long(s.imu.front().t_us, s.imu.back().t_us, opt.max_span_s, "IMU samples", "TimeUS");
  }
  if (!why.empty()) throw std::runtime_error(name + ": " + why);
}

}  // namespace

ArdupilotImport import_ardupilot(const std::vector<uint8_t>& bytes, const std::string& name,
                                 const ArdupilotImportOptions& opt) {
  ArdupilotImport imp;
  imp.streams = collect_ardupilot_streams(bytes, name, &imp.read);
  const ArdupilotStreams& s = imp.streams;
  if (s.imu.empty()) {
    throw std::runtime_error(name + ": no IMU messages (instance 0) in " + std::to_string(imp.read.messages) +
                             " DataFlash messages: expected IMU GyrX..AccZ, the samples the control-loop grid is built on");
  }
  ImportedFlight& f = imp.flight;
  f.source = name;
  std::vector<std::string>& w = f.warnings;
  damage_warnings(imp.read, w);
  keep_streams_on_timeline(imp.streams, w);
  check_span(s, name, opt);
  f.vehicle = detect_vehicle(s, opt, w);
  imp.logged_vehicle = logged_vehicle_of(s.firmware);
  f.loop_rate_hz = f.vehicle == ImportedVehicle::kRover ? 50.0 : 400.0;
  const LocalFrame origin = choose_origin(s, w);
  const core::Vehicle table_vehicle = f.vehicle == ImportedVehicle::kRover ? core::Vehicle::kRover : core::Vehicle::kCopter;
  ArdupilotEvents ev = import_ardupilot_events(s, table_vehicle, origin);
  f.events = std::move(ev.events);
  std::string off_event;
  if (const size_t n = keep_events_near_ticks(&f.events, s.imu.front().t_us, s.imu.back().t_us, &off_event)) {
    w.push_back(std::to_string(n) + " events timed more than " + std::to_string(kEventMarginUs / 1000000) +
                " s outside the IMU samples (the first: " + off_event + ") were dropped as damaged");
  }
  f.unmapped_params = std::move(ev.unmapped_params);
  imp.boot_params = std::move(ev.boot_params);
  imp.boot_unmapped = std::move(ev.boot_unmapped);
  imp.boot_set = ev.boot_set;
  imp.calibration = std::move(ev.calibration);
  w.insert(w.end(), ev.warnings.begin(), ev.warnings.end());
  TickBuildStats ts;
  f.ticks = build_ardupilot_ticks(s, f.vehicle, origin, pwm_scaling(first_values(s), f.vehicle, w), &ts, &w);
  stream_warnings(s, ts, w);
  return imp;
}

ArdupilotImport import_ardupilot_file(const std::string& path, const ArdupilotImportOptions& opt) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return import_ardupilot(bytes, path, opt);
}

std::string ardupilot_import_report(const ArdupilotImport& imp) {
  const ImportedFlight& f = imp.flight;
  std::ostringstream o;
  o << "source: " << f.source << "\nfirmware: " << (imp.streams.firmware.empty() ? "(not in the log)" : imp.streams.firmware)
    << "\nvehicle: " << (f.vehicle == ImportedVehicle::kRover ? "rover" : "quad") << "\nloop rate: " << f.loop_rate_hz
    << " Hz\nticks: " << f.ticks.size() << "\nevents: " << f.events.size() << "\nestimate from: "
    << (imp.streams.kf_source.empty() ? "POS/GPS" : imp.streams.kf_source) << "\n\nbytes: " << imp.read.file_bytes
    << "\nmessages decoded: " << imp.read.messages << "\nskipped: " << imp.read.garbage_bytes << " bytes in "
    << imp.read.garbage_runs << " stretches, " << imp.read.messages_before_garbage << " messages right before garbage, "
    << imp.read.unknown_type_headers << " unknown-type headers, "
    << imp.read.bad_length_messages << " bad-length messages, torn tail " << imp.read.torn_tail_bytes << " bytes\n";
  o << "\nmapped messages (type count):\n";
  for (const auto& [name, n] : imp.streams.mapped) o << "  " << name << " " << n << "\n";
  o << "\nnot mapped (type count):\n";
  for (const auto& [name, n] : imp.streams.unmapped) o << "  " << name << " " << n << "\n";
  o << "\nboot parameter dump: " << imp.boot_params.size() << " parameters, "
    << imp.boot_params.size() - imp.boot_unmapped.size() << " known to our ParamTable (" << imp.boot_set
    << " differ from our defaults and are set at the first tick), " << imp.boot_unmapped.size() << " not:\n";
  for (const std::string& n : imp.boot_unmapped) o << "  " << n << "\n";
  o << "\nsensor calibration (already applied by the vehicle to the logged IMU / MAG; not replayed) ("
    << imp.calibration.size() << "):\n";
  for (const std::string& c : imp.calibration) o << "  " << c << "\n";
  o << "\nparameter sets in flight not mapped (" << f.unmapped_params.size() << "):\n";
  for (const std::string& p : f.unmapped_params) o << "  " << p << "\n";
  o << "\nwarnings (" << f.warnings.size() << "):\n";
  for (const std::string& w : f.warnings) o << "  " << w << "\n";
  return o.str();
}

}  // namespace rvp::importers
