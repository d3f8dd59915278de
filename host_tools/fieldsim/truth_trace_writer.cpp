#include "host_tools/fieldsim/truth_trace_writer.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace rvp::fieldsim {
namespace {
void put(std::string& line, double v, int decimals) {
  char buf[48];
  if (std::fabs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.000"
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  line.append(buf, r.ptr);
  line.push_back(',');
}
}  // namespace

TruthTraceWriter::TruthTraceWriter(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error(path + ": cannot create");
  std::fputs("t_s,pos_n_m,pos_e_m,pos_d_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_rad,pitch_rad,yaw_rad,"
             "p_radps,q_radps,r_radps,motor1,motor2,motor3,motor4,wind_n_mps,wind_e_mps,wind_d_mps,"
             "battery_v,armed,on_mission,path_dev_m,est_pos_n_m,est_pos_e_m,est_pos_d_m\n", f_);
  line_.reserve(512);
}

TruthTraceWriter::~TruthTraceWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void TruthTraceWriter::on_tick(const TickRecord& r) {
  line_.clear();
  const TruthState& s = *r.truth;
  put(line_, r.t_s, 4);
  for (int i = 0; i < 3; ++i) put(line_, s.pos_ned_m[i], 4);
  for (int i = 0; i < 3; ++i) put(line_, s.vel_ned_mps[i], 4);
  const Eigen::Vector3d e = euler_zyx(s.att_body_to_ned);
  for (int i = 0; i < 3; ++i) put(line_, e[i], 5);
  for (int i = 0; i < 3; ++i) put(line_, s.rates_body_radps[i], 5);
  for (int i = 0; i < 4; ++i) put(line_, static_cast<double>(r.cmd->motor[i]), 5);
  for (int i = 0; i < 3; ++i) put(line_, r.wind_ned_mps[i], 4);
  put(line_, r.battery_v, 3);
  line_.append(r.armed ? "1," : "0,");
  line_.append(r.on_mission ? "1," : "0,");
  put(line_, r.path_deviation_m, 4);
  for (int i = 0; i < 3; ++i) put(line_, static_cast<double>(r.estimate->pos_ned_m[i]), 4);
  line_.back() = '\n';
  std::fwrite(line_.data(), 1, line_.size(), f_);
}

void TruthTraceWriter::close() {
  if (f_ == nullptr) return;
  const bool bad = std::ferror(f_) != 0;
  const bool close_failed = std::fclose(f_) != 0;
  f_ = nullptr;
  if (bad || close_failed) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace rvp::fieldsim
