// RoverPlantParams: the truth constants of the simulated 4-wheel skid-free rover (SimRover-class,
// treated as a bicycle). Host only; never exposed to the vehicle side or to system identification.
#pragma once

namespace rvp::fieldsim {

struct RoverPlantParams {
  double mass_kg = 4.2;
  double izz_kgm2 = 0.11;
  double lf_m = 0.17;  // CG to front axle
  double lr_m = 0.19;  // CG to rear axle
  double cg_height_m = 0.09;

  // Steering servo: angle and rate limits, first-order lag.
  double steer_max_deg = 28.0;
  double steer_rate_max_degps = 200.0;
  double steer_tau_s = 0.06;

  // Drive: force demand = throttle * max force, tapering with speed (motor back-EMF); lag.
  double drive_force_max_n = 26.0;
  double top_speed_mps = 6.5;
  double motor_tau_s = 0.12;
  double brake_force_max_n = 30.0;

  // Tyres: linear cornering stiffness per axle, saturating at mu * axle load.
  double cornering_front_npr = 95.0;
  double cornering_rear_npr = 110.0;
  double tyre_mu = 0.8;
  double rolling_coeff = 0.035;  // rolling resistance / weight
  double cda_m2 = 0.04;          // 0.5 rho CdA on airspeed
  double air_density_kgm3 = 1.225;

  // Contact with obstacles.
  double body_radius_m = 0.28;
  double contact_stiffness_npm = 4000.0;
  double contact_damping_nspm = 120.0;
  double contact_friction = 0.9;
  double crash_impact_mps = 4.0;  // obstacle hit faster than this breaks the rover
};

}  // namespace rvp::fieldsim
