// L1Nav: rover path following on straight legs (L1 / pure-pursuit guidance after AP_L1_Control's
// idea; own code). The look-ahead distance is L1 = NAVL1_DAMPING * NAVL1_PERIOD * speed / pi
// (at least 1 m); the aim point lies on the leg L1 ahead of the vehicle's projection; the lateral
// acceleration demand is 2 v^2 sin(eta) / L1, eta = bearing to the aim point - course.
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/param_table.hpp"

namespace rvp::core {

class L1Nav {
 public:
  void load_params(const ParamTable& params) noexcept;
  // Returns the lateral acceleration demand (m/s/s, + = turn right). heading_rad: vehicle
  // heading (course when moving); speed_mps >= 0.
  float update(const float origin_ne_m[2], const float dest_ne_m[2], const float pos_ne_m[2],
               float heading_rad, float speed_mps) noexcept;
  float crosstrack_m() const noexcept { return xtrack_m_; }
  float along_track_m() const noexcept { return along_m_; }
  float leg_length_m() const noexcept { return length_m_; }
  float dist_to_dest_m() const noexcept { return dist_dest_m_; }

 private:
  float period_s_ = 8.0f;
  float damping_ = 0.75f;
  float xtrack_m_ = 0.0f;
  float along_m_ = 0.0f;
  float length_m_ = 0.0f;
  float dist_dest_m_ = 0.0f;
};

}  // namespace rvp::core
