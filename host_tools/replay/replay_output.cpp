#include "host_tools/replay/replay_output.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "host_tools/report/svg_plot.hpp"

namespace rvp::replay {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string num(double v, int digits = 4) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string json_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f || !(f << text)) throw std::runtime_error("cannot write " + path);
}

void state_columns(std::ostringstream& os, const rvp::core::VehicleState& s) {
  for (float v : s.pos_ned_m) os << ',' << num(v);
  for (float v : s.vel_ned_mps) os << ',' << num(v);
  for (float v : s.euler_rad) os << ',' << num(static_cast<double>(v) * kRadToDeg, 3);
  for (float v : s.rates_body_radps) os << ',' << num(v, 5);
}

constexpr const char* kStateHeader =
    "pos_n_m,pos_e_m,pos_d_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_deg,p_radps,q_radps,r_radps";

std::string error_json(const TraceError& e) {
  return "{\"mean_pos_m\": " + num(e.mean_pos_m) + ", \"max_pos_m\": " + num(e.max_pos_m) +
         ", \"mean_att_deg\": " + num(e.mean_att_deg) + ", \"max_att_deg\": " + num(e.max_att_deg) +
         ", \"samples\": " + std::to_string(e.samples) + "}";
}

}  // namespace

void write_trace_csv(const ReplayOutcome& o, const std::string& path) {
  std::ostringstream os;
  os << "t_s," << kStateHeader << ",motor1,motor2,motor3,motor4,armed,synced\n";
  for (const ReplaySample& s : o.trace) {
    os << num(static_cast<double>(s.t_us) * 1e-6, 6);
    state_columns(os, s.state);
    for (float m : s.cmd.motor) os << ',' << num(m);
    os << ',' << (s.armed ? 1 : 0) << ',' << (s.synced ? 1 : 0) << '\n';
  }
  write_file(path, os.str());
}

void write_recorded_csv(const ReplayInput& in, const std::string& path) {
  std::ostringstream os;
  os << "t_s," << kStateHeader << '\n';
  for (const StateSample& s : in.states) {
    os << num(static_cast<double>(s.t_us) * 1e-6, 6);
    state_columns(os, s.state);
    os << '\n';
  }
  write_file(path, os.str());
}

std::string outcome_line(const ReplayOutcome& o) {
  std::ostringstream os;
  os << "replay [" << o.policy << "]: ";
  if (o.accident.happened) {
    os << "ACCIDENT " << o.accident.kind << " at t=" << num(o.accident.t_s, 2) << " s";
  } else {
    os << "no accident in " << num(o.replayed_s, 1) << " s";
  }
  if (o.reproduced.has_value()) os << "; outcome " << (*o.reproduced ? "MATCHES" : "DIFFERS FROM") << " the recording";
  os << "; before the accident vs recorded states: mean pos " << num(o.pre_accident.mean_pos_m, 2) << " m, att "
     << num(o.pre_accident.mean_att_deg, 2) << " deg (" << (o.normal_matched ? "matches" : "DIFFERS") << ")";
  return os.str();
}

std::string outcome_json(const ReplayInput& in, const ReplayOutcome& o) {
  std::ostringstream os;
  os << "{\n  \"policy\": \"" << json_escape(o.policy) << "\",\n";
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(o.policy_hash));
  os << "  \"policy_hash\": \"" << hash << "\",\n";
  os << "  \"vehicle\": \"" << (in.quad() ? "quad" : "rover") << "\",\n";
  os << "  \"model_id\": \"" << json_escape(in.model.model_id) << "\",\n";
  os << "  \"replayed_s\": " << num(o.replayed_s) << ",\n  \"ticks\": " << o.ticks << ",\n";
  os << "  \"accident\": " << (o.accident.happened ? "true" : "false") << ",\n";
  os << "  \"accident_kind\": \"" << (o.accident.happened ? o.accident.kind : "none") << "\",\n";
  os << "  \"accident_t_s\": " << num(o.accident.happened ? o.accident.t_s : 0.0) << ",\n";
  os << "  \"recorded_accident\": "
     << (in.accident.recorded_happened.has_value() ? (*in.accident.recorded_happened ? "true" : "false") : "null")
     << ",\n";
  os << "  \"reproduced\": " << (o.reproduced.has_value() ? (*o.reproduced ? "true" : "false") : "null") << ",\n";
  os << "  \"pre_accident_error\": " << error_json(o.pre_accident) << ",\n";
  os << "  \"normal_matched\": " << (o.normal_matched ? "true" : "false") << ",\n";
  char digest[32];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(o.digest));
  os << "  \"digest\": \"" << digest << "\",\n";
  os << "  \"events\": [";
  for (size_t i = 0; i < o.events.size(); ++i) {
    const AppliedEvent& e = o.events[i];
    os << (i == 0 ? "\n" : ",\n") << "    {\"t_s\": " << num(static_cast<double>(e.t_us) * 1e-6, 6)
       << ", \"index\": " << e.index << ", \"what\": \"" << json_escape(e.what) << "\", \"result\": \""
       << json_escape(e.result) << "\"}";
  }
  os << "\n  ]\n}\n";
  return os.str();
}

std::string replay_svg(const ReplayInput& in, const ReplayOutcome& o) {
  auto series_of = [&](int group, int axis, bool replayed) {
    rvp::report::SvgSeries s;
    s.name = replayed ? "replayed" : "recorded";
    s.colour = replayed ? "#d62728" : "#1f77b4";
    auto value = [&](const rvp::core::VehicleState& st) {
      return group == 0 ? static_cast<double>(st.pos_ned_m[axis]) : static_cast<double>(st.euler_rad[axis]) * kRadToDeg;
    };
    if (replayed) {
      for (const ReplaySample& r : o.trace) {
        s.x.push_back(static_cast<double>(r.t_us) * 1e-6);
        s.y.push_back(value(r.state));
      }
    } else {
      for (const StateSample& r : in.states) {
        s.x.push_back(static_cast<double>(r.t_us) * 1e-6);
        s.y.push_back(value(r.state));
      }
    }
    return s;
  };
  const char* names[2][3] = {{"position north", "position east", "position down"}, {"roll", "pitch", "yaw"}};
  std::vector<std::string> plots;
  for (int g = 0; g < 2; ++g) {
    for (int a = 0; a < 3; ++a) {
      rvp::report::SvgPlotSpec spec;
      spec.title = std::string(names[g][a]) + ": recorded (state records) vs replayed";
      spec.x_label = "t (s)";
      spec.y_label = g == 0 ? "m" : "deg";
      spec.height_px = 220;
      plots.push_back(rvp::report::svg_line_plot(spec, {series_of(g, a, false), series_of(g, a, true)}));
    }
  }
  return rvp::report::svg_stack(plots, 900, 220);
}

void write_replay_outputs(const ReplayInput& in, const ReplayOutcome& o, const std::string& dir) {
  std::filesystem::create_directories(dir);
  write_trace_csv(o, dir + "/replay.csv");
  write_recorded_csv(in, dir + "/recorded.csv");
  write_file(dir + "/outcome.json", outcome_json(in, o));
  write_file(dir + "/replay.svg", replay_svg(in, o));
}

}  // namespace rvp::replay
