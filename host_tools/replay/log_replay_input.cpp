#include "host_tools/replay/log_replay_input.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "host_tools/logfile/input_file.hpp"

namespace rvp::replay {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

void copy3(const google::protobuf::RepeatedField<float>& v, float out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v.size() == 3 ? v.Get(i) : 0.0f;
}

rvp::core::MissionItem mission_item_from(const rvp::proto::MissionItemEvent& m) {
  rvp::core::MissionItem it{};
  it.cmd = static_cast<rvp::core::MissionCmd>(m.command());
  it.x_m = static_cast<float>(m.x()) * 1e-4f;
  it.y_m = static_cast<float>(m.y()) * 1e-4f;
  it.alt_m = -m.z();
  it.param = m.param1();
  const bool at_origin = m.x() == 0 && m.y() == 0;
  it.here = at_origin && (it.cmd == rvp::core::MissionCmd::kTakeoff || it.cmd == rvp::core::MissionCmd::kLand ||
                          it.cmd == rvp::core::MissionCmd::kRtl);
  return it;
}

class EventCollector {
 public:
  EventCollector(ReplayInput* in, bool quad) : in_(in), quad_(quad) {}

  void add(const rvp::proto::LogEvent& e) {
    const uint64_t t = e.t_us();
    if (!e.has_mission_item() || e.mission_item().started()) flush_mission();
    if (e.has_param_set()) {
      in_->events.push_back(ReplayEvent::param_set(t, e.param_set().name(), e.param_set().new_value()));
    } else if (e.has_mode_change()) {
      const auto& m = e.mode_change();
      std::string name = mode_name_from_number(quad_, m.new_mode());
      if (name.empty()) name = m.new_name();
      target(m.source()).push_back(ReplayEvent::mode_change(t, name));
    } else if (e.has_arm()) {
      target(e.arm().source()).push_back(ReplayEvent::arm(t, e.arm().armed()));
    } else if (e.has_mission_item()) {
      const auto& m = e.mission_item();
      if (m.started()) return;  // the replayed autopilot activates its own items
      if (pending_ && (t != mission_t_us_ || m.seq() == 0)) flush_mission();
      if (!pending_) {
        pending_ = true;
        mission_t_us_ = t;
        mission_.clear();
      }
      (void)mission_.add(mission_item_from(m));
    }
  }
  void flush_mission() {
    if (!pending_) return;
    in_->events.push_back(ReplayEvent::mission_upload(mission_t_us_, mission_));
    pending_ = false;
  }

 private:
  std::vector<ReplayEvent>& target(rvp::proto::EventSource s) {
    return s == rvp::proto::SOURCE_GCS ? in_->events : in_->autopilot_events;
  }
  ReplayInput* in_;
  bool quad_;
  bool pending_ = false;
  uint64_t mission_t_us_ = 0;
  rvp::core::Mission mission_;
};

void merge_raw(const rvp::proto::RawSensors& r, RawSensorSample* s) {
  s->t_us = r.t_us();
  s->frame.t_us = r.t_us();
  copy3(r.gyro_body_radps(), s->frame.imu.gyro_body_radps);
  copy3(r.accel_body_mps2(), s->frame.imu.accel_body_mps2);
  if (r.has_gps()) {
    s->has_gps = true;
    auto& g = s->frame.gps;
    g.fresh = r.gps().fresh();
    g.has_fix = r.gps().fix() >= rvp::proto::GPS_FIX_2D;
    g.num_sats = static_cast<uint8_t>(std::min<uint32_t>(255, r.gps().num_sats()));
    copy3(r.gps().pos_ned_m(), g.pos_ned_m);
    copy3(r.gps().vel_ned_mps(), g.vel_ned_mps);
    g.hacc_m = r.gps().hacc_m();
  }
  if (r.has_baro()) {
    s->has_baro = true;
    s->frame.baro.fresh = r.baro().fresh();
    s->frame.baro.alt_m = r.baro().alt_m();
  }
  if (r.has_mag()) {
    s->has_mag = true;
    s->frame.mag.fresh = r.mag().fresh();
    copy3(r.mag().field_body_ga(), s->frame.mag.field_body_ga);
  }
  if (r.has_range()) {
    s->has_range = true;
    s->frame.range.fresh = r.range().fresh();
    s->frame.range.healthy = r.range().healthy();
    s->frame.range.dist_m = r.range().dist_m();
  }
}

}  // namespace

ReplayModel replay_model_from(const rvp::core::LoggerModel& m) {
  ReplayModel r;
  r.quad = m.quad;
  r.rover = m.rover;
  r.model_id.assign(m.model_id.data(), m.model_id.size());
  return r;
}

ReplayInput replay_input_from_log(const rvp::logfile::LogFile& log, const rvp::core::LoggerModel& model) {
  ReplayInput in;
  const rvp::proto::Boot& b = log.boot;
  if (b.loop_rate_hz() == 0) throw std::invalid_argument(log.path + ": no Boot record with a loop rate");
  in.boot.vehicle = b.vehicle();
  in.boot.loop_rate_hz = b.loop_rate_hz();
  in.boot.state_rate_hz = b.state_rate_hz();
  in.boot.model_id = b.model_id();
  in.boot.model_digest = b.model_digest();
  const bool model_quad = model.vehicle == rvp::core::pb::VehicleType::kQuad;
  if (model_quad != in.quad()) {
    throw std::invalid_argument(log.path + ": a " + (in.quad() ? "quad" : "rover") + " log, but the model (" +
                                std::string(model.model_id.data(), model.model_id.size()) + ") is for a " + (model_quad ? "quad" : "rover"));
  }
  in.model = replay_model_from(model);
  in.synth.has_rangefinder = in.quad();
  in.accident.definition.set_crash(true);

  EventCollector events(&in, in.quad());
  in.t_start_us = log.records.empty() ? 0 : log.records.front().t_us;  // records are sorted by t_us
  for (const rvp::logfile::LogEntry& e : log.records) {
    const rvp::proto::LogRecord& r = e.record;
    in.t_end_us = std::max(in.t_end_us, e.t_us);
    if (r.has_event()) {
      events.add(r.event());
    } else if (r.has_state()) {
      StateSample s;
      s.t_us = r.state().t_us();
      copy3(r.state().pos_ned_m(), s.state.pos_ned_m);
      copy3(r.state().vel_ned_mps(), s.state.vel_ned_mps);
      copy3(r.state().euler_rad(), s.state.euler_rad);
      copy3(r.state().rates_body_radps(), s.state.rates_body_radps);
      in.states.push_back(s);
    } else if (r.has_disturbance()) {
      DisturbanceSample d;
      d.t_us = r.disturbance().t_us();
      copy3(r.disturbance().lin_accel_ned_mps2(), d.lin_accel_ned_mps2);
      copy3(r.disturbance().ang_accel_body_radps2(), d.ang_accel_body_radps2);
      in.disturbances.push_back(d);
    } else if (r.has_raw_sensors()) {
      if (in.raw_sensors.empty() || in.raw_sensors.back().t_us != r.raw_sensors().t_us()) {
        in.raw_sensors.emplace_back();
      }
      merge_raw(r.raw_sensors(), &in.raw_sensors.back());
    }
  }
  events.flush_mission();
  return in;
}

std::vector<rvp::fieldsim::ObstacleShape> obstacles_from_scenario(const rvp::proto::Environment& env) {
  using rvp::fieldsim::ObstacleKind;
  std::vector<rvp::fieldsim::ObstacleShape> out;
  for (const auto& o : env.obstacle()) {
    rvp::fieldsim::ObstacleShape s;
    s.north_m = o.north_m();
    s.east_m = o.east_m();
    s.yaw_rad = o.yaw_deg() * kDegToRad;
    double dx = 0.5, dy = 0.5, dh = 1.8;  // person-sized default
    if (o.kind() == rvp::proto::Obstacle::OBSTACLE_WALL) {
      s.kind = ObstacleKind::kWall;
      dx = 0.3, dy = 10.0, dh = 3.0;
    } else if (o.kind() == rvp::proto::Obstacle::OBSTACLE_CONE) {
      s.kind = ObstacleKind::kCone;
      dx = 0.35, dy = 0.35, dh = 0.7;
    } else {
      s.kind = ObstacleKind::kPerson;
    }
    s.size_x_m = o.size_x_m() > 0.0 ? o.size_x_m() : dx;
    s.size_y_m = o.size_y_m() > 0.0 ? o.size_y_m() : dy;
    s.height_m = o.height_m() > 0.0 ? o.height_m() : dh;
    out.push_back(s);
  }
  return out;
}

AccidentSpec accident_spec_from(const rvp::proto::Scenario& scenario) {
  AccidentSpec a;
  a.definition = scenario.accident();
  a.planned_mission = scenario.mission();
  a.obstacles = obstacles_from_scenario(scenario.environment());
  return a;
}

namespace {

constexpr const char* kJsonSpace = " \t\n\v\f\r";
constexpr double kMaxAccidentTimeS = 1.0e7;  // 115 days
constexpr const char* kNumberChars = "-0123456789.eE+";

// "origin:line: key: what", the line being the one `at` is on.
[[noreturn]] void accident_json_error(const std::string& text, const std::string& origin, size_t at,
                                      const std::string& key, const std::string& what) {
  const size_t line = 1 + static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  throw std::runtime_error(origin + ":" + std::to_string(line) + ": \"" + key + "\": " + what);
}

// A token quoted in an error: a damaged file's may be megabytes long.
std::string quoted_token(const std::string& token) {
  return "'" + (token.size() > 40 ? token.substr(0, 40) + "...' (" + std::to_string(token.size()) + " characters)"
                                  : token + "'");
}

// A JSON number as written by `rvplayer fly` (finite, no trailing garbage).
double accident_json_number(const std::string& text, const std::string& origin, size_t at, const std::string& key,
                            const std::string& token) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(token, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != token.size() || !std::isfinite(v)) {
    accident_json_error(text, origin, at, key, "expected a finite number, found " + quoted_token(token));
  }
  return v;
}

size_t skip_space(const std::string& text, size_t at) {
  const size_t p = text.find_first_not_of(kJsonSpace, at);
  return p == std::string::npos ? text.size() : p;
}

// The characters from `at` on that are (accept) or are not (!accept) in `set`.
std::string span_of(const std::string& text, size_t at, const char* set, bool accept) {
  const size_t end = accept ? text.find_first_not_of(set, at) : text.find_first_of(set, at);
  return text.substr(at, (end == std::string::npos ? text.size() : end) - at);
}

// The offset of the first "key" that a ':' follows (whitespace aside), and in *value that of its
// value; npos if there is none. Plain scans, not std::regex: libstdc++'s matcher recurses once per
// character, and a token of 50 KB (8 KB in an ASan build) overflowed the stack.
size_t key_at(const std::string& text, const std::string& key, size_t* value) {
  const std::string quoted = "\"" + key + "\"";
  for (size_t k = text.find(quoted); k != std::string::npos; k = text.find(quoted, k + 1)) {
    const size_t colon = skip_space(text, k + quoted.size());
    if (colon < text.size() && text[colon] == ':') {
      *value = skip_space(text, colon + 1);
      return k;
    }
  }
  return std::string::npos;
}

// "[n, e, d]" at `at`: the three number tokens and their offsets; false unless brackets and commas.
bool number_triple_at(const std::string& text, size_t at, std::array<std::string, 3>* tokens,
                      std::array<size_t, 3>* offsets) {
  if (at >= text.size() || text[at] != '[') return false;
  for (size_t k = 0; k < 3; ++k) {
    (*offsets)[k] = skip_space(text, at + 1);  // after the '[' or the ','
    (*tokens)[k] = span_of(text, (*offsets)[k], kNumberChars, true);
    at = skip_space(text, (*offsets)[k] + (*tokens)[k].size());
    if (at >= text.size() || text[at] != (k < 2 ? ',' : ']')) return false;
  }
  return true;
}

}  // namespace

void parse_accident_json(const std::string& text, const std::string& origin, AccidentSpec* spec) {
  // Absent keys leave the spec as it is, so a file cut short or not an accident.json at all would
  // otherwise pass as "nothing recorded": the object must be closed and say whether it happened.
  const size_t first = text.find_first_not_of(" \t\r\n");
  const size_t last = text.find_last_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{' || text[last] != '}') {
    throw std::runtime_error(origin + ": not a complete JSON object (cut short?); expected the accident.json "
                             "`rvplayer fly --out` writes");
  }
  size_t v = 0;
  const bool has_accident_key = key_at(text, "accident", &v) != std::string::npos;
  if (has_accident_key) {
    const std::string token = span_of(text, v, ",}\t\n\v\f\r ", false);
    if (token != "true" && token != "false") {
      accident_json_error(text, origin, v, "accident", "expected true or false, found " + quoted_token(token));
    }
    spec->recorded_happened = token == "true";
  }
  if (key_at(text, "kind", &v) != std::string::npos && v < text.size() && text[v] == '"') {
    const size_t close = text.find('"', v + 1);
    if (close != std::string::npos) {
      const std::string kind = text.substr(v + 1, close - v - 1);
      spec->recorded_kind = kind == "none" ? "" : kind;
    }
  }
  if (key_at(text, "t_s", &v) != std::string::npos) {
    const std::string token = span_of(text, v, kNumberChars, true);
    const double t_s = accident_json_number(text, origin, v, "t_s", token);
    // The replay turns it into microseconds since boot (uint64_t): a negative or huge time would
    // be undefined there, and no log of ours spans more than days.
    if (t_s < 0.0 || t_s > kMaxAccidentTimeS) {
      accident_json_error(text, origin, v, "t_s",
                          "expected seconds since boot, 0 to " + std::to_string(static_cast<long>(kMaxAccidentTimeS)) +
                              ", found " + quoted_token(token));
    }
    spec->recorded_t_s = t_s;
  }
  const size_t pos_key = key_at(text, "pos_ned_m", &v);
  if (pos_key != std::string::npos) {
    std::array<std::string, 3> tokens;
    std::array<size_t, 3> offsets{};
    if (!number_triple_at(text, v, &tokens, &offsets)) {
      accident_json_error(text, origin, pos_key, "pos_ned_m", "expected [north, east, down] in metres");
    }
    std::array<double, 3> p{};
    for (size_t k = 0; k < 3; ++k) p[k] = accident_json_number(text, origin, offsets[k], "pos_ned_m", tokens[k]);
    spec->genuine_pos_ned_m = p;
  }
  if (key_at(text, "vehicle", &v) != std::string::npos && v < text.size() && text[v] == '"') {
    const size_t close = text.find('"', v + 1);
    if (close != std::string::npos) spec->recorded_vehicle = text.substr(v + 1, close - v - 1);
  }
  if (!has_accident_key) {
    throw std::runtime_error(origin + ": no \"accident\" key (true or false): not an accident.json of `rvplayer fly`");
  }
}

void read_accident_json(const std::string& path, AccidentSpec* spec) {
  std::string text, error;
  if (!rvp::logfile::read_input_file(path, "an accident.json (`rvplayer fly --out`)", &text, &error)) {
    throw std::runtime_error(error);
  }
  parse_accident_json(text, path, spec);
}

}  // namespace rvp::replay
