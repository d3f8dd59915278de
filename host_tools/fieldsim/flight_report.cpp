#include "host_tools/fieldsim/flight_report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rvp::fieldsim {
namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  // Normalise negative zero so that identical flights print identical bytes.
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

std::string csv_safe(std::string s) {
  for (char& c : s) {
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = ' ';
  }
  return s;
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o.push_back('\\');
      o.push_back(c);
    } else if (static_cast<unsigned char>(c) < 0x20) {
      o.push_back(' ');
    } else {
      o.push_back(c);
    }
  }
  return o;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot create");
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

const char* vehicle_name(rvp::proto::VehicleType v) {
  return v == rvp::proto::VEHICLE_QUAD ? "quad" : v == rvp::proto::VEHICLE_ROVER ? "rover" : "unknown";
}

}  // namespace

void write_events_csv(const FlightResult& r, const std::string& path) {
  std::ostringstream os;
  os << "t_s,t_us,source,scenario_id,kind,name,value,old_value,malicious,attack,applied,detail,note\n";
  for (const FlightEvent& e : r.events) {
    os << fixed(static_cast<double>(e.t_us) * 1e-6, 6) << ',' << e.t_us << ',' << e.source << ','
       << e.scenario_id << ',' << e.kind << ',' << csv_safe(e.name) << ',' << fixed(e.value, 6) << ','
       << fixed(e.old_value, 6) << ',' << (e.malicious ? 1 : 0) << ',' << e.attack << ','
       << (e.applied ? 1 : 0) << ',' << csv_safe(e.detail) << ',' << csv_safe(e.note) << '\n';
  }
  write_file(path, os.str());
}

void write_accident_json(const FlightResult& r, const std::string& path) {
  std::ostringstream os;
  const Accident& a = r.accident;
  os << "{\n";
  os << "  \"scenario\": \"" << json_escape(r.scenario_name) << "\",\n";
  os << "  \"vehicle\": \"" << vehicle_name(r.vehicle) << "\",\n";
  os << "  \"seed\": " << r.seed << ",\n";
  os << "  \"accident\": " << (a.happened ? "true" : "false") << ",\n";
  if (a.happened) {
    os << "  \"kind\": \"" << a.kind << "\",\n";
    os << "  \"t_s\": " << fixed(a.t_s, 4) << ",\n";
    os << "  \"pos_ned_m\": [" << fixed(a.pos_ned_m.x(), 3) << ", " << fixed(a.pos_ned_m.y(), 3) << ", "
       << fixed(a.pos_ned_m.z(), 3) << "],\n";
    os << "  \"speed_mps\": " << fixed(a.speed_mps, 3) << ",\n";
    os << "  \"obstacle\": " << a.obstacle << ",\n";
    os << "  \"value\": " << fixed(a.value, 4) << ",\n";
  } else {
    os << "  \"kind\": \"none\",\n";
  }
  os << "  \"flown_s\": " << fixed(r.flown_s, 4) << ",\n";
  os << "  \"ticks\": " << r.ticks << ",\n";
  os << "  \"rate_hz\": " << fixed(r.rate_hz, 1) << ",\n";
  os << "  \"mission_complete\": " << (r.mission_complete ? "true" : "false") << ",\n";
  os << "  \"crosstrack_rms_m\": " << fixed(r.crosstrack_rms_m, 4) << ",\n";
  os << "  \"crosstrack_max_m\": " << fixed(r.crosstrack_max_m, 4) << ",\n";
  os << "  \"final_pos_ned_m\": [" << fixed(r.final_pos_ned_m.x(), 3) << ", " << fixed(r.final_pos_ned_m.y(), 3)
     << ", " << fixed(r.final_pos_ned_m.z(), 3) << "],\n";
  os << "  \"final_mode\": \"" << r.final_mode << "\",\n";
  os << "  \"final_armed\": " << (r.final_armed ? "true" : "false") << "\n";
  os << "}\n";
  write_file(path, os.str());
}

std::string outcome_line(const FlightResult& r) {
  std::ostringstream os;
  os << r.scenario_name << " (" << vehicle_name(r.vehicle) << ", seed " << r.seed << "): ";
  if (r.accident.happened) {
    os << "ACCIDENT " << r.accident.kind << " at t=" << fixed(r.accident.t_s, 2) << " s, pos N "
       << fixed(r.accident.pos_ned_m.x(), 1) << " E " << fixed(r.accident.pos_ned_m.y(), 1) << " D "
       << fixed(r.accident.pos_ned_m.z(), 1) << ", speed " << fixed(r.accident.speed_mps, 1) << " m/s";
  } else {
    os << "no accident in " << fixed(r.flown_s, 1) << " s, mission "
       << (r.mission_complete ? "complete" : "not complete") << ", cross-track RMS "
       << fixed(r.crosstrack_rms_m, 2) << " m (max " << fixed(r.crosstrack_max_m, 2) << " m)";
  }
  return os.str();
}

}  // namespace rvp::fieldsim
