#include "host_tools/fieldsim/profile_trace_writer.hpp"

#include <charconv>
#include <stdexcept>

namespace rvp::fieldsim {
namespace {

void put(std::string& line, float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  line.append(buf, r.ptr);
  line.push_back(',');
}

void put3(std::string& line, const float (&v)[3]) {
  for (float x : v) put(line, x);
}

}  // namespace

ProfileTraceWriter::ProfileTraceWriter(const std::string& path, rvp::proto::VehicleType vehicle,
                                       uint32_t rate_hz, uint64_t seed,
                                       const std::string& scenario_name)
    : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error(path + ": cannot create");
  const char* v = vehicle == rvp::proto::VEHICLE_QUAD ? "quad" : vehicle == rvp::proto::VEHICLE_ROVER ? "rover" : "unknown";
  std::fprintf(f_, "# rvp_profile_trace v%d vehicle=%s rate_hz=%u seed=%llu scenario=%s\n",
               kProfileTraceVersion, v, rate_hz, static_cast<unsigned long long>(seed),
               scenario_name.c_str());
  std::fputs("t_us,est_pos_n_m,est_pos_e_m,est_pos_d_m,est_vel_n_mps,est_vel_e_mps,est_vel_d_mps,"
             "est_roll_rad,est_pitch_rad,est_yaw_rad,est_p_radps,est_q_radps,est_r_radps,"
             "gyro_x_radps,gyro_y_radps,gyro_z_radps,accel_x_mps2,accel_y_mps2,accel_z_mps2,"
             "cmd1,cmd2,cmd3,cmd4,armed\n", f_);
  line_.reserve(512);
}

ProfileTraceWriter::~ProfileTraceWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void ProfileTraceWriter::on_tick(const TickRecord& r) {
  line_.clear();
  line_.append(std::to_string(r.frame->t_us));
  line_.push_back(',');
  const rvp::core::VehicleState& e = *r.estimate;
  put3(line_, e.pos_ned_m);
  put3(line_, e.vel_ned_mps);
  put3(line_, e.euler_rad);
  put3(line_, e.rates_body_radps);
  put3(line_, r.frame->imu.gyro_body_radps);
  put3(line_, r.frame->imu.accel_body_mps2);
  for (float m : r.cmd->motor) put(line_, m);
  line_.append(r.armed ? "1\n" : "0\n");
  std::fwrite(line_.data(), 1, line_.size(), f_);
}

void ProfileTraceWriter::close() {
  if (f_ == nullptr) return;
  const bool bad = std::ferror(f_) != 0;
  const bool close_failed = std::fclose(f_) != 0;
  f_ = nullptr;
  if (bad || close_failed) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace rvp::fieldsim
