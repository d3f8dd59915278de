#include "host_tools/sysid/profile_trace.hpp"

#include <openssl/evp.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "host_tools/logfile/input_file.hpp"

namespace rvp::sysid {
namespace {

constexpr const char* kColumns =
    "t_us,est_pos_n_m,est_pos_e_m,est_pos_d_m,est_vel_n_mps,est_vel_e_mps,est_vel_d_mps,"
    "est_roll_rad,est_pitch_rad,est_yaw_rad,est_p_radps,est_q_radps,est_r_radps,"
    "gyro_x_radps,gyro_y_radps,gyro_z_radps,accel_x_mps2,accel_y_mps2,accel_z_mps2,"
    "cmd1,cmd2,cmd3,cmd4,armed";
constexpr int kFields = 24;

[[noreturn]] void fail(const std::string& path, size_t line, const std::string& what) {
  throw TraceError(path + ":" + std::to_string(line) + ": " + what);
}

std::array<uint8_t, 32> sha256_of(const std::string& bytes) {
  std::array<uint8_t, 32> out{};
  unsigned int len = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), out.data(), &len, EVP_sha256(), nullptr) != 1 || len != 32) {
    throw std::runtime_error("SHA-256 failed");
  }
  return out;
}

// "key=value" token of the header line.
std::string header_value(const std::string& header, const std::string& key) {
  std::istringstream in(header);
  std::string tok;
  while (in >> tok) {
    if (tok.rfind(key + "=", 0) == 0) return tok.substr(key.size() + 1);
  }
  return "";
}

void parse_header(ProfileTrace& t, const std::string& line) {
  if (line.rfind("# rvp_profile_trace ", 0) != 0) {
    fail(t.path, 1, "expected the header '# rvp_profile_trace v1 vehicle=... rate_hz=...', got '" +
                        line.substr(0, 60) + "' (is this a profile.csv from `rvplayer fly --profile-trace`?)");
  }
  std::istringstream in(line);
  std::string hash, magic, version;
  in >> hash >> magic >> version;
  if (version != "v1") fail(t.path, 1, "expected format version v1, got '" + version + "'");
  const std::string v = header_value(line, "vehicle");
  if (v == "quad") t.vehicle = rvp::proto::VEHICLE_QUAD;
  else if (v == "rover") t.vehicle = rvp::proto::VEHICLE_ROVER;
  else fail(t.path, 1, "expected vehicle=quad or vehicle=rover, got '" + v + "'");
  const std::string rate = header_value(line, "rate_hz");
  const auto r = std::from_chars(rate.data(), rate.data() + rate.size(), t.rate_hz);
  if (r.ec != std::errc() || r.ptr != rate.data() + rate.size() || t.rate_hz == 0 || t.rate_hz > 10000) {
    fail(t.path, 1, "expected rate_hz=<1..10000>, got '" + rate + "'");
  }
  const std::string seed = header_value(line, "seed");
  (void)std::from_chars(seed.data(), seed.data() + seed.size(), t.seed);
  t.scenario = header_value(line, "scenario");
}

template <typename T>
T field(const ProfileTrace& t, size_t line_no, int col, const char* b, const char* e) {
  T v{};
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e) {
    fail(t.path, line_no, "column " + std::to_string(col + 1) + ": expected a number, got '" +
                              std::string(b, e) + "'");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) fail(t.path, line_no, "column " + std::to_string(col + 1) + ": not finite");
  }
  return v;
}

ProfileSample parse_row(const ProfileTrace& t, size_t line_no, const std::string& line) {
  const char* p = line.data();
  const char* end = p + line.size();
  const char* starts[kFields];
  const char* ends[kFields];
  int n = 0;
  while (true) {
    const char* c = p;
    while (c < end && *c != ',') ++c;
    if (n < kFields) {
      starts[n] = p;
      ends[n] = c;
    }
    ++n;
    if (c >= end) break;
    p = c + 1;
  }
  if (n != kFields) {
    fail(t.path, line_no, "expected " + std::to_string(kFields) + " comma-separated fields, got " +
                              std::to_string(n) + " (truncated or corrupt row)");
  }
  ProfileSample s;
  s.t_us = field<uint64_t>(t, line_no, 0, starts[0], ends[0]);
  float v[22];
  for (int i = 0; i < 22; ++i) v[i] = field<float>(t, line_no, i + 1, starts[i + 1], ends[i + 1]);
  for (int i = 0; i < 3; ++i) {
    s.est.pos_ned_m[i] = v[i];
    s.est.vel_ned_mps[i] = v[3 + i];
    s.est.euler_rad[i] = v[6 + i];
    s.est.rates_body_radps[i] = v[9 + i];
    s.gyro_radps[i] = v[12 + i];
    s.accel_mps2[i] = v[15 + i];
  }
  for (int i = 0; i < 4; ++i) s.cmd.motor[i] = v[18 + i];
  const int armed = field<int>(t, line_no, 23, starts[23], ends[23]);
  if (armed != 0 && armed != 1) fail(t.path, line_no, "column 24 (armed): expected 0 or 1");
  s.armed = armed == 1;
  return s;
}

}  // namespace

const char* vehicle_name(rvp::proto::VehicleType v) {
  if (v == rvp::proto::VEHICLE_QUAD) return "quad";
  if (v == rvp::proto::VEHICLE_ROVER) return "rover";
  return "unknown";
}

ProfileTrace read_profile_trace(const std::string& path_or_dir) {
  namespace fs = std::filesystem;
  ProfileTrace t;
  t.path = fs::is_directory(path_or_dir) ? (fs::path(path_or_dir) / "profile.csv").string() : path_or_dir;
  std::string bytes, error;
  if (!rvp::logfile::read_input_file(t.path, "a profile trace (fly the profile with `rvplayer fly SCENARIO --out DIR --profile-trace`)",
                                     &bytes, &error)) {
    throw std::runtime_error(error);
  }
  t.sha256 = sha256_of(bytes);

  size_t pos = 0;
  size_t line_no = 0;
  auto next_line = [&](std::string& out) {
    if (pos >= bytes.size()) return false;
    size_t nl = bytes.find('\n', pos);
    if (nl == std::string::npos) nl = bytes.size();
    out.assign(bytes, pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    return true;
  };
  std::string line;
  if (!next_line(line)) fail(t.path, 1, "empty file: expected the profile-trace header");
  parse_header(t, line);
  if (!next_line(line) || line != kColumns) {
    fail(t.path, 2, std::string("expected the column line '") + kColumns + "'");
  }
  const uint64_t step_us = 1000000ULL / t.rate_hz;
  t.samples.reserve(bytes.size() / 200);
  while (next_line(line)) {
    if (line.empty() && pos >= bytes.size()) break;
    ProfileSample s = parse_row(t, line_no, line);
    if (!t.samples.empty()) {
      const uint64_t prev = t.samples.back().t_us;
      if (s.t_us <= prev || s.t_us - prev > step_us + 1 || s.t_us - prev + 1 < step_us) {
        fail(t.path, line_no, "t_us " + std::to_string(s.t_us) + " after " + std::to_string(prev) +
                                  ": expected one tick of " + std::to_string(step_us) +
                                  " us (rows missing or out of order)");
      }
    }
    t.samples.push_back(s);
  }
  if (!bytes.empty() && bytes.back() != '\n') {
    fail(t.path, line_no, "last row is not terminated by a newline (truncated write)");
  }
  t.name = t.scenario + "_s" + std::to_string(t.seed);
  return t;
}

}  // namespace rvp::sysid
