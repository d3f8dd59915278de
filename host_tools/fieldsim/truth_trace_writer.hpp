// TruthTraceWriter: writes truth.csv, the full-rate ground-truth trace of a simulated flight (one
// row per control tick). For evaluation only: nothing on the vehicle side ever sees it. Host only.
//
// Columns (SI units, NED / FRD, radians): t_s, pos_n_m, pos_e_m, pos_d_m, vel_n_mps, vel_e_mps,
// vel_d_mps, roll_rad, pitch_rad, yaw_rad, p_radps, q_radps, r_radps, motor1..motor4 (the
// autopilot's commands; rover: throttle, steering, 0, 0), wind_n_mps, wind_e_mps, wind_d_mps,
// battery_v, armed, on_mission, path_dev_m, est_pos_n_m, est_pos_e_m, est_pos_d_m (the
// autopilot's own estimate, for spoofing evaluation). Fixed-point decimal text: the bytes depend
// only on the values, so identical flights give identical files.
#pragma once
#include <cstdio>
#include <string>

#include "host_tools/fieldsim/flight_runner.hpp"

namespace rvp::fieldsim {

class TruthTraceWriter final : public FlightObserver {
 public:
  explicit TruthTraceWriter(const std::string& path);  // throws std::runtime_error
  ~TruthTraceWriter() override;
  TruthTraceWriter(const TruthTraceWriter&) = delete;
  TruthTraceWriter& operator=(const TruthTraceWriter&) = delete;

  void on_tick(const TickRecord& r) override;
  void close();  // throws on a write error

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  std::string line_;
};

}  // namespace rvp::fieldsim
