#include "host_tools/fieldsim/scenario_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include "host_tools/logfile/input_file.hpp"

namespace rvp::fieldsim {
namespace {

// Collects the first error with its position; the parser reports line/column 0-based.
class CollectingErrors final : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!has_error_) {
      has_error_ = true;
      line_ = line;
      column_ = column;
      message_ = message;
    }
  }
  void AddWarning(int, google::protobuf::io::ColumnNumber, const std::string&) override {}

  bool has_error_ = false;
  int line_ = 0;
  int column_ = 0;
  std::string message_;
};

constexpr double kMaxWaypointRange_m = 50000.0;

[[noreturn]] void fail(const std::string& source, const std::string& field, const std::string& what) {
  throw ScenarioError(source + ": field '" + field + "': " + what);
}

void check_finite(double v, const std::string& source, const std::string& field) {
  if (!std::isfinite(v)) fail(source, field, "must be a finite number");
}

void check_non_negative(double v, const std::string& source, const std::string& field) {
  check_finite(v, source, field);
  if (v < 0.0) fail(source, field, "must be >= 0 (got " + std::to_string(v) + ")");
}

void check_vector(const google::protobuf::RepeatedField<double>& v, bool allow_one,
                  const std::string& source, const std::string& field) {
  if (!(v.size() == 3 || (allow_one && v.size() == 1))) {
    fail(source, field, std::string("needs ") + (allow_one ? "1 or 3" : "3") + " components, got " +
                            std::to_string(v.size()));
  }
  for (int i = 0; i < v.size(); ++i) check_finite(v.Get(i), source, field);
}

bool sensor_is_vector(rvp::proto::Sensor s) {
  return s == rvp::proto::SENSOR_GPS || s == rvp::proto::SENSOR_GYRO ||
         s == rvp::proto::SENSOR_ACCEL || s == rvp::proto::SENSOR_COMPASS;
}

void check_sensor_vector(rvp::proto::Sensor s, const google::protobuf::RepeatedField<double>& v,
                         const std::string& source, const std::string& field_prefix,
                         const std::string& vec_name) {
  if (s == rvp::proto::SENSOR_UNKNOWN) fail(source, field_prefix + ".sensor", "must be set");
  check_vector(v, !sensor_is_vector(s), source, field_prefix + "." + vec_name);
  if (sensor_is_vector(s) && v.size() != 3) {
    fail(source, field_prefix + "." + vec_name, "this sensor needs 3 components");
  }
}

// The identifier before the last ':' left of (line, column) in text, or "" if there is none.
std::string field_before(const std::string& text, int line, int column) {
  size_t begin_of_line = 0;
  for (int i = 0; i < line; ++i) {
    const size_t nl = text.find('\n', begin_of_line);
    if (nl == std::string::npos) return "";
    begin_of_line = nl + 1;
  }
  const size_t end_of_line = std::min(text.find('\n', begin_of_line), text.size());
  const std::string row = text.substr(begin_of_line, end_of_line - begin_of_line);
  const size_t col = std::min(row.size(), static_cast<size_t>(std::max(0, column)));
  size_t colon = row.rfind(':', col);
  if (colon == std::string::npos) return "";
  size_t end = colon;
  while (end > 0 && row[end - 1] == ' ') --end;
  size_t begin = end;
  while (begin > 0 && (std::isalnum(static_cast<unsigned char>(row[begin - 1])) != 0 || row[begin - 1] == '_')) {
    --begin;
  }
  return row.substr(begin, end - begin);
}

// Where the parser saw the field a validation error names ("mission.waypoint[2].north_m"), as
// "line:column: " (1-based), or "" when the path is not in the text (a field left at its
// default) or cannot be followed.
std::string location_of(const std::string& path, const google::protobuf::TextFormat::ParseInfoTree& root) {
  const google::protobuf::Descriptor* d = rvp::proto::Scenario::descriptor();
  const google::protobuf::TextFormat::ParseInfoTree* tree = &root;
  size_t pos = 0;
  while (tree != nullptr && d != nullptr && pos <= path.size()) {
    const size_t dot = std::min(path.find('.', pos), path.size());
    std::string part = path.substr(pos, dot - pos);
    int index = -1;
    const size_t bracket = part.find('[');
    if (bracket != std::string::npos) {
      index = std::atoi(part.c_str() + bracket + 1);
      part.resize(bracket);
    }
    const google::protobuf::FieldDescriptor* f = d->FindFieldByName(part);
    if (f == nullptr) return "";
    if (f->is_repeated() && index < 0) index = 0;  // the repeated field as a whole: its first entry
    if (dot == path.size()) {
      const google::protobuf::TextFormat::ParseLocation at = tree->GetLocation(f, index);
      if (at.line < 0) return "";
      return std::to_string(at.line + 1) + ":" + std::to_string(at.column + 1) + ": ";
    }
    tree = tree->GetTreeForNested(f, index);
    d = f->message_type();
    pos = dot + 1;
  }
  return "";
}

// libprotobuf places an unknown enum value's error at the token after it (past blank lines): the
// value's own first occurrence is where the user has to look.
void place_at_value(const std::string& text, const std::string& message, int* line, int* column) {
  const std::string tag = "enumeration value of \"";
  const size_t at = message.find(tag);
  if (at == std::string::npos) return;
  const size_t close = message.find('"', at + tag.size());
  if (close == std::string::npos) return;
  const std::string value = message.substr(at + tag.size(), close - at - tag.size());
  const size_t where = value.empty() ? std::string::npos : text.find(value);
  if (where == std::string::npos) return;
  *line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(where), '\n'));
  const size_t line_start = text.rfind('\n', where);
  *column = static_cast<int>(line_start == std::string::npos ? where : where - line_start - 1);
}

}  // namespace

rvp::proto::Scenario parse_scenario_text(const std::string& text, const std::string& source_name) {
  rvp::proto::Scenario s;
  google::protobuf::TextFormat::Parser parser;
  CollectingErrors errors;
  parser.RecordErrorsTo(&errors);
  google::protobuf::TextFormat::ParseInfoTree locations;
  parser.WriteLocationsTo(&locations);
  if (!parser.ParseFromString(text, &s)) {
    place_at_value(text, errors.message_, &errors.line_, &errors.column_);
    std::ostringstream os;
    os << source_name << ":" << (errors.line_ + 1) << ":" << (errors.column_ + 1) << ": ";
    // Name the field whose value failed, from the source line (the parser says only "Expected
    // integer" for a bad value).
    const std::string field = field_before(text, errors.line_, errors.column_);
    if (!field.empty()) os << "field '" << field << "': ";
    os << (errors.has_error_ ? errors.message_ : std::string("parse error"));
    throw ScenarioError(os.str());
  }
  try {
    validate_scenario(s, source_name);
  } catch (const ScenarioError& e) {
    // "SRC: field 'PATH': why" -> "SRC:LINE:COL: field 'PATH': why" where the text has PATH.
    const std::string what = e.what();
    const std::string head = source_name + ": field '";
    if (what.rfind(head, 0) != 0) throw;
    const size_t close = what.find('\'', head.size());
    const std::string at = close == std::string::npos ? "" : location_of(what.substr(head.size(), close - head.size()), locations);
    if (at.empty()) throw;
    throw ScenarioError(source_name + ":" + at + what.substr(source_name.size() + 2));
  }
  return s;
}

rvp::proto::Scenario load_scenario_file(const std::string& path) {
  std::string text, error;
  if (!rvp::logfile::read_input_file(path, "a scenario file (.txtpb, scenarios/)", &text, &error)) {
    throw ScenarioError(error);
  }
  return parse_scenario_text(text, path);
}

void validate_scenario(const rvp::proto::Scenario& s, const std::string& src) {
  using rvp::proto::Event;
  if (s.vehicle() != rvp::proto::VEHICLE_QUAD && s.vehicle() != rvp::proto::VEHICLE_ROVER) {
    fail(src, "vehicle", "must be VEHICLE_QUAD or VEHICLE_ROVER");
  }
  check_finite(s.duration_s(), src, "duration_s");
  if (s.duration_s() <= 0.0 || s.duration_s() > 86400.0) fail(src, "duration_s", "must be in (0, 86400]");
  check_finite(s.initial_yaw_deg(), src, "initial_yaw_deg");
  check_non_negative(s.payload_kg(), src, "payload_kg");
  check_non_negative(s.payload_cda_m2(), src, "payload_cda_m2");
  if (s.payload_kg() > 1.5) fail(src, "payload_kg", "at most 1.5 kg (the airframe could not lift more)");
  if (s.mission().waypoint_size() == 0) fail(src, "mission.waypoint", "the mission needs at least one waypoint");
  if (s.mission().waypoint_size() > 28) fail(src, "mission.waypoint", "at most 28 waypoints (autopilot capacity)");
  for (int i = 0; i < s.mission().waypoint_size(); ++i) {
    const auto& w = s.mission().waypoint(i);
    const std::string f = "mission.waypoint[" + std::to_string(i) + "]";
    check_finite(w.north_m(), src, f + ".north_m");
    check_finite(w.east_m(), src, f + ".east_m");
    // The missions are flown in a flat-earth frame around home (and GPS positions are float32
    // metres): beyond tens of km both stop meaning what they say.
    if (std::abs(w.north_m()) > kMaxWaypointRange_m) fail(src, f + ".north_m", "more than 50 km from home");
    if (std::abs(w.east_m()) > kMaxWaypointRange_m) fail(src, f + ".east_m", "more than 50 km from home");
    if (w.alt_m() > 10000.0) fail(src, f + ".alt_m", "more than 10 km above home");
    check_non_negative(w.hold_s(), src, f + ".hold_s");
    if (s.vehicle() == rvp::proto::VEHICLE_QUAD && !(w.alt_m() > 0.5)) {
      fail(src, f + ".alt_m", "a quad waypoint needs an altitude above 0.5 m");
    }
  }
  check_non_negative(s.mission().takeoff_alt_m(), src, "mission.takeoff_alt_m");
  check_non_negative(s.mission().start_s(), src, "mission.start_s");

  const auto& env = s.environment();
  check_non_negative(env.wind_speed_mps(), src, "environment.wind_speed_mps");
  check_finite(env.wind_dir_deg(), src, "environment.wind_dir_deg");
  check_non_negative(env.turbulence().intensity_mps(), src, "environment.turbulence.intensity_mps");
  check_non_negative(env.turbulence().length_scale_m(), src, "environment.turbulence.length_scale_m");
  auto check_gust = [&](const rvp::proto::Gust& g, const std::string& f) {
    check_non_negative(g.t_start_s(), src, f + ".t_start_s");
    check_non_negative(g.rise_s(), src, f + ".rise_s");
    check_non_negative(g.hold_s(), src, f + ".hold_s");
    check_non_negative(g.fall_s(), src, f + ".fall_s");
    check_non_negative(g.speed_mps(), src, f + ".speed_mps");
    check_finite(g.dir_deg(), src, f + ".dir_deg");
  };
  for (int i = 0; i < env.gust_size(); ++i) check_gust(env.gust(i), "environment.gust[" + std::to_string(i) + "]");
  for (int i = 0; i < env.obstacle_size(); ++i) {
    const auto& o = env.obstacle(i);
    const std::string f = "environment.obstacle[" + std::to_string(i) + "]";
    if (o.kind() == rvp::proto::Obstacle::OBSTACLE_UNKNOWN) fail(src, f + ".kind", "must be set");
    check_non_negative(o.size_x_m(), src, f + ".size_x_m");
    check_non_negative(o.size_y_m(), src, f + ".size_y_m");
    check_non_negative(o.height_m(), src, f + ".height_m");
  }
  for (int i = 0; i < env.canyon_size(); ++i) {
    const auto& c = env.canyon(i);
    const std::string f = "environment.canyon[" + std::to_string(i) + "]";
    if (!(c.north_max_m() > c.north_min_m())) fail(src, f + ".north_max_m", "must exceed north_min_m");
    if (!(c.east_max_m() > c.east_min_m())) fail(src, f + ".east_max_m", "must exceed east_min_m");
    check_non_negative(c.extra_noise_m(), src, f + ".extra_noise_m");
  }

  for (int i = 0; i < s.event_size(); ++i) {
    const Event& e = s.event(i);
    const std::string f = "event[" + std::to_string(i) + "]";
    check_non_negative(e.t_s(), src, f + ".t_s");
    switch (e.action_case()) {
      case Event::kParamSet:
        if (e.param_set().name().empty() || e.param_set().name().size() > 16) {
          fail(src, f + ".param_set.name", "needs an ArduPilot parameter name (1-16 characters)");
        }
        check_finite(e.param_set().value(), src, f + ".param_set.value");
        break;
      case Event::kMode:
        if (e.mode().mode().empty()) fail(src, f + ".mode.mode", "must name a mode");
        break;
      case Event::kArm:
        break;
      case Event::kGradualSpoof: {
        const auto& g = e.gradual_spoof();
        check_sensor_vector(g.sensor(), g.direction(), src, f + ".gradual_spoof", "direction");
        double n2 = 0.0;
        for (double v : g.direction()) n2 += v * v;
        if (!(n2 > 0.0)) fail(src, f + ".gradual_spoof.direction", "must not be zero");
        if (!(g.rate_per_s() > 0.0)) fail(src, f + ".gradual_spoof.rate_per_s", "must be > 0");
        check_non_negative(g.max_offset(), src, f + ".gradual_spoof.max_offset");
        check_non_negative(g.duration_s(), src, f + ".gradual_spoof.duration_s");
        break;
      }
      case Event::kShortSpoof: {
        const auto& sp = e.short_spoof();
        check_sensor_vector(sp.sensor(), sp.offset(), src, f + ".short_spoof", "offset");
        if (!(sp.duration_s() > 0.0)) fail(src, f + ".short_spoof.duration_s", "must be > 0");
        break;
      }
      case Event::kExternalForce:
        check_vector(e.external_force().force_ned_n(), false, src, f + ".external_force.force_ned_n");
        if (!(e.external_force().duration_s() > 0.0)) fail(src, f + ".external_force.duration_s", "must be > 0");
        break;
      case Event::kGust:
        check_gust(e.gust(), f + ".gust");
        break;
      case Event::ACTION_NOT_SET:
        fail(src, f, "has no action (param_set, mode, arm, gradual_spoof, short_spoof, external_force, gust)");
    }
    if (e.attack() != rvp::proto::ATTACK_NONE && !e.malicious()) {
      fail(src, f + ".malicious", "an event with an attack kind must be marked malicious: true");
    }
  }
  const auto& a = s.accident();
  check_non_negative(a.max_deviation_m(), src, "accident.max_deviation_m");
  check_non_negative(a.oscillation_deg(), src, "accident.oscillation_deg");
  check_non_negative(a.oscillation_window_s(), src, "accident.oscillation_window_s");
  check_non_negative(a.collision_contact_s(), src, "accident.collision_contact_s");
}

}  // namespace rvp::fieldsim
