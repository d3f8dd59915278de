// ProfileTraceWriter: writes profile.csv, the full-rate trace a vehicle itself could record on a
// profile flight (paper §III-A): the autopilot's own state estimate, the IMU readings it read and
// the actuator commands it produced, one row per control tick (quad 400 Hz, rover 50 Hz). It is
// the only input system identification (host_tools/sysid) learns from; ground truth is never in it.
// Host only. Enabled by `rvplayer fly --profile-trace` (FlyOptions::profile_trace).
//
// Format (version 1; also in SPEC.md next to this file):
//   line 1: "# rvp_profile_trace v1 vehicle=<quad|rover> rate_hz=<N> seed=<N> scenario=<name>"
//   line 2: column names: t_us, est_pos_n_m, est_pos_e_m, est_pos_d_m, est_vel_n_mps,
//           est_vel_e_mps, est_vel_d_mps, est_roll_rad, est_pitch_rad, est_yaw_rad, est_p_radps,
//           est_q_radps, est_r_radps, gyro_x_radps, gyro_y_radps, gyro_z_radps, accel_x_mps2,
//           accel_y_mps2, accel_z_mps2, cmd1..cmd4, armed
//   then one row per tick. Row k holds the estimate after the autopilot's update at tick k, the
//   IMU sample that update read, and the command it output (applied over [t_k, t_k+1)).
// Floats are the exact float32 values, written in shortest round-trip decimal form
// (std::to_chars), so a reader recovers the bits and identical flights give identical files.
//
// Complexity O(1) per tick / Allocates one line buffer at construction / not thread-safe.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

#include "host_tools/fieldsim/flight_runner.hpp"

namespace rvp::fieldsim {

inline constexpr int kProfileTraceVersion = 1;
inline constexpr int kProfileTraceColumns = 24;

class ProfileTraceWriter final : public FlightObserver {
 public:
  // Throws std::runtime_error when the file cannot be created.
  ProfileTraceWriter(const std::string& path, rvp::proto::VehicleType vehicle, uint32_t rate_hz,
                     uint64_t seed, const std::string& scenario_name);
  ~ProfileTraceWriter() override;
  ProfileTraceWriter(const ProfileTraceWriter&) = delete;
  ProfileTraceWriter& operator=(const ProfileTraceWriter&) = delete;

  void on_tick(const TickRecord& r) override;
  void close();  // throws on a write error

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  std::string line_;
};

}  // namespace rvp::fieldsim
