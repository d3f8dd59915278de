// VehicleState: the logged and modelled state vector s(t) (paper §III-B2).
// Quad uses all 12 entries; rover uses x, y, yaw, vx, vy (body-frame forward/lateral speed is
// the rover model's business; here vel is NED) and yaw rate, with the rest zero.
#pragma once

namespace rvp::core {

struct VehicleState {
  float pos_ned_m[3];
  float vel_ned_mps[3];
  float euler_rad[3];        // roll, pitch, yaw (ZYX), yaw in (-pi, pi]
  float rates_body_radps[3];  // p, q, r
};

constexpr int kQuadStateCount = 12;

}  // namespace rvp::core
