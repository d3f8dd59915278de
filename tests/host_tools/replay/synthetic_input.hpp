// Synthetic replay inputs for the replayer tests (no log needed). The model coefficients here
// are made-up plausible values for a small quad / rover, not anything identified or taken from
// the field simulator's plant.
#pragma once
#include "host_tools/replay/replay_input.hpp"

namespace rvp::replay::testing {

inline ReplayModel synthetic_quad_model() {
  ReplayModel m;
  m.quad.thrust_mps2 = 6.0f;  // 24 m/s^2 at full throttle: hover near u = 0.64
  m.quad.drag_xy_per_s = 0.25f;
  m.quad.drag_z_per_s = 0.3f;
  m.quad.roll_accel_radps2 = 90.0f;
  m.quad.pitch_accel_radps2 = 90.0f;
  m.quad.yaw_accel_radps2 = 12.0f;
  m.quad.rate_damping_rp_per_s = 2.0f;
  m.quad.rate_damping_y_per_s = 1.0f;
  m.model_id = "synthetic-quad";
  return m;
}

// A rover whose model has no drag and no throttle authority: motion comes from disturbances
// alone, so their effect can be integrated by hand.
inline ReplayInput passive_rover_input(double duration_s) {
  ReplayInput in;
  in.boot.vehicle = rvp::proto::VEHICLE_ROVER;
  in.boot.loop_rate_hz = 50;
  in.synth.has_rangefinder = false;
  in.t_end_us = static_cast<uint64_t>(duration_s * 1e6);
  return in;
}

// Appends a recorded disturbance sample: accel_n_mps2 north from t_us on (zero-order hold).
inline void push_disturbance_n(ReplayInput* in, uint64_t t_us, float accel_n_mps2) {
  DisturbanceSample d;
  d.t_us = t_us;
  d.lin_accel_ned_mps2[0] = accel_n_mps2;
  in->disturbances.push_back(d);
}

// A quad mission: upload, AUTO, arm at 1 s; takeoff to 5 m then a 20 m leg north.
inline ReplayInput quad_mission_input(double duration_s) {
  ReplayInput in;
  in.boot.vehicle = rvp::proto::VEHICLE_QUAD;
  in.boot.loop_rate_hz = 400;
  in.model = synthetic_quad_model();
  rvp::core::Mission m;
  (void)m.add(rvp::core::Mission::takeoff(5.0f));
  (void)m.add(rvp::core::Mission::waypoint(20.0f, 0.0f, 5.0f));
  in.events.push_back(ReplayEvent::mission_upload(0, m));
  in.events.push_back(ReplayEvent::mode_change(0, "AUTO"));
  in.events.push_back(ReplayEvent::arm(1000000, true));
  in.events.push_back(ReplayEvent::param_set(3000000, "WPNAV_SPEED", 300.0f));
  in.events.push_back(ReplayEvent::param_set(4000000, "PSC_VELXY_P", 3.0f));
  in.accident.definition.set_crash(true);
  in.t_end_us = static_cast<uint64_t>(duration_s * 1e6);
  // A deterministic, wiggly disturbance at 50 Hz.
  for (uint64_t t = 0; t <= in.t_end_us; t += 20000) {
    DisturbanceSample d;
    d.t_us = t;
    const float k = static_cast<float>(t / 20000 % 17) - 8.0f;
    d.lin_accel_ned_mps2[0] = 0.05f * k;
    d.lin_accel_ned_mps2[1] = -0.03f * k;
    d.ang_accel_body_radps2[0] = 0.02f * k;
    in.disturbances.push_back(d);
  }
  return in;
}

}  // namespace rvp::replay::testing
