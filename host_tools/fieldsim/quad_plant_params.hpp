// QuadPlantParams: the truth constants of the simulated quadrotor. Host only.
//
// These are the physical world's secrets. Nothing on the vehicle side (core/, the on-board model,
// the autopilot's defaults) and nothing in system identification may read them; only the plant
// and the tests that check what sysid recovers. The airframe is a 1.6 kg X-quad (Iris-class)
// whose hover throttle is about 0.45 on a fresh battery; the autopilot is not told either.
#pragma once

namespace rvp::fieldsim {

struct QuadPlantParams {
  double mass_kg = 1.6;
  double ixx_kgm2 = 0.0185;
  double iyy_kgm2 = 0.0195;
  double izz_kgm2 = 0.0335;
  double arm_m = 0.2;  // centre to motor axis; motors at 45 deg (X frame)

  // Motors and propellers.
  double hover_throttle = 0.45;  // command that hovers at battery_ref_v (defines max thrust)
  double thrust_expo = 0.55;     // thrust fraction = (1-e) c + e c^2 at full speed ratio
  double motor_tau_up_s = 0.033;
  double motor_tau_down_s = 0.048;
  double torque_per_thrust_m = 0.016;  // rotor drag torque / thrust
  double rotor_inertia_kgm2 = 6.0e-6;  // reaction torque on speed changes
  double rotor_max_radps = 1050.0;
  double rotor_drag_coeff = 0.075;     // N per (m/s) of in-plane airspeed at full rotor speed

  // Body aerodynamics (quadratic drag, 0.5 rho CdA).
  double air_density_kgm3 = 1.225;
  double cda_xy_m2 = 0.030;
  double cda_z_m2 = 0.060;
  double angular_drag_nms = 0.0012;  // rotational damping per rad/s

  // Battery (4S LiPo): open-circuit voltage falls with charge used, internal resistance sags.
  double battery_full_v = 16.7;
  double battery_empty_v = 14.0;
  double battery_capacity_ah = 5.0;
  double battery_resistance_ohm = 0.028;
  double battery_ref_v = 16.3;  // loaded voltage at which hover_throttle was measured
  double motor_max_current_a = 20.0;

  // Landing gear: four contact points below the arms.
  double gear_half_span_m = 0.11;
  double gear_height_m = 0.12;  // body origin above the gear tips
  double gear_compression_m = 0.004;  // static compression
  double ground_friction = 0.7;

  // Crash thresholds of the truth world (what breaks the airframe).
  double crash_impact_mps = 3.0;
  double crash_tilt_deg = 60.0;
  double crash_tilt_height_m = 0.6;
  double collision_radius_m = 0.3;
};

}  // namespace rvp::fieldsim
