// Acceptance (issue 4): identified models explain held-out accelerations, recover the plant's
// thrust and drag where the model has an equivalent, expose the wind as the residual, and
// identification is deterministic.
//
// Plant constants (QuadPlantParams) are read here ONLY to check the identified coefficients;
// sysid itself gets nothing but the profile traces.
#include <algorithm>
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "host_tools/fieldsim/quad_plant_params.hpp"
#include "host_tools/fieldsim/rover_plant_params.hpp"
#include "host_tools/sysid/model_file.hpp"
#include "host_tools/sysid/sysid_run.hpp"
#include "profile_flights.hpp"

namespace rvp::sysid {
namespace {

constexpr double kQuadFlight_s = 30.0;
constexpr double kRoverFlight_s = 40.0;

SysidRequest quad_request() {
  SysidRequest r;
  r.vehicle = rvp::proto::VEHICLE_QUAD;
  r.fit = {test::profile_dir("profile_quad_steps", 1, kQuadFlight_s),
           test::profile_dir("profile_quad_turns", 2, kQuadFlight_s)};
  r.held_out = {test::profile_dir("profile_quad_turns", 101, kQuadFlight_s),
                test::profile_dir("profile_quad_steps", 102, kQuadFlight_s)};
  return r;
}

SysidRequest rover_request() {
  SysidRequest r;
  r.vehicle = rvp::proto::VEHICLE_ROVER;
  r.fit = {test::profile_dir("profile_rover_steps", 1, kRoverFlight_s),
           test::profile_dir("profile_rover_turns", 2, kRoverFlight_s)};
  r.held_out = {test::profile_dir("profile_rover_turns", 101, kRoverFlight_s),
                test::profile_dir("profile_rover_steps", 102, kRoverFlight_s)};
  return r;
}

const SysidOutcome& quad() {
  static const SysidOutcome o = run_sysid(quad_request());
  return o;
}

const SysidOutcome& rover() {
  static const SysidOutcome o = run_sysid(rover_request());
  return o;
}

TEST(QuadSysid, HeldOutAccelerationsExplainedPerAxis) {
  const StateStats& s = quad().held_out_stats;
  std::printf("%s", format_report(quad().model, s, "held-out").c_str());
  for (int i : {3, 4, 5}) EXPECT_GE(s.r2[static_cast<size_t>(i)], 0.95) << "linear accel " << state_name(i);
  for (int i : {9, 10, 11}) EXPECT_GE(s.r2[static_cast<size_t>(i)], 0.95) << "angular accel " << state_name(i);
}

TEST(QuadSysid, ThrustAndDragMatchThePlantsEquivalents) {
  const rvp::fieldsim::QuadPlantParams p;
  const auto& c = quad().model.quad;
  // Thrust: the plant's steady rotor thrust per motor is T_full·τ_p(u)·(V/V_ref)², with
  // τ_p(u) = (1 − e_p)u + e_p·u² and T_full = m·g / (4·τ_p(u_hover)); the model's is
  // m·k_T·τ(u) of the same form. So k_T ≙ T_full/m · mean (V/V_ref)² over the fit flights
  // (battery sag is not in the model: it is averaged in), and e ≙ e_p.
  const auto frac = [&](double u) { return (1 - p.thrust_expo) * u + p.thrust_expo * u * u; };
  const double t_full_per_kg = 9.80665 / 4.0 / frac(p.hover_throttle);
  double v2 = 0.0, n = 0.0, rotor_sum = 0.0, num = 0.0, den = 0.0;
  for (const std::string& dir : quad_request().fit) {
    for (const test::TruthRow& r : test::read_truth(dir)) {
      if (r.motor[0] < 0.2) continue;  // on the ground, motors idle
      const double vr = r.battery_v / p.battery_ref_v;
      v2 += vr * vr;
      for (double u : r.motor) rotor_sum += std::sqrt(frac(u)) * vr;
      // Least-squares linear equivalent of the quadratic body drag q·|v|·v_x on these speeds.
      const double sp = std::hypot(r.vel_ned[0], r.vel_ned[1]);
      num += sp * (r.vel_ned[0] * r.vel_ned[0] + r.vel_ned[1] * r.vel_ned[1]);
      den += r.vel_ned[0] * r.vel_ned[0] + r.vel_ned[1] * r.vel_ned[1];
      n += 1.0;
    }
  }
  const double k_t_equiv = t_full_per_kg * v2 / n;
  // Drag: rotor drag k_rd·Σ(ω/ω_max) (mean rotor-speed sum of the flights) plus the body drag
  // 0.5·ρ·CdA·|v| linearised as above, per kg: the linear D_xy that best matches the plant.
  const double drag_equiv = (p.rotor_drag_coeff * rotor_sum / n + 0.5 * p.air_density_kgm3 * p.cda_xy_m2 * num / den) / p.mass_kg;
  std::printf("k_T %.4f vs plant-equivalent %.4f; expo %.3f vs %.3f; D_xy %.4f vs %.4f; lag %.4f s\n",
              static_cast<double>(c.thrust_mps2), k_t_equiv, static_cast<double>(c.thrust_expo), p.thrust_expo,
              static_cast<double>(c.drag_xy_per_s), drag_equiv, static_cast<double>(c.motor_lag_s));
  EXPECT_NEAR(c.thrust_mps2, k_t_equiv, 0.10 * k_t_equiv);
  EXPECT_NEAR(c.drag_xy_per_s, drag_equiv, 0.10 * drag_equiv);
  // Motor lag: the plant's rotor spin-up / spin-down time constants bracket the identified lag.
  EXPECT_GT(c.motor_lag_s, 0.5 * p.motor_tau_up_s);
  EXPECT_LT(c.motor_lag_s, 1.5 * p.motor_tau_down_s);
}

// The wind flights are held out (never fitted). The residual is the measured acceleration (IMU,
// static bias removed: measured_derivative.hpp) minus the model's; at HEAD before that bias
// removal, east correlated 0.68 only: the turn-on accelerometer bias of seed 3 (0.17 m/s² body x)
// rotated from north into east when the quad turned east at the first waypoint.
TEST(QuadSysid, WindResidualTracksTheInjectedWindForce) {
  for (const uint64_t seed : {3u, 103u}) {
    const std::string dir = test::profile_dir("profile_quad_wind", seed, kQuadFlight_s);
    const ProfileTrace t = read_profile_trace(dir);
    const TraceEvaluation ev = evaluate_trace(quad().model, t);
    const std::vector<test::TruthRow> truth = test::read_truth(dir);
    ASSERT_EQ(truth.size(), t.samples.size());
    // The plant's aerodynamic force per kg depends on the airspeed v − w; the wind's share is
    // F(v − w) − F(v) (rotor drag on the rotor-speed sum + body drag), in NED. The rotor-speed
    // ratios are the plant's (quad_plant.cpp): target √τ_p(u)·V/V_ref (the battery's loaded
    // voltage), followed with the spin-up / spin-down time constants; at truth row k the rotors
    // have absorbed the commands up to tick k − 1 (a constant target over a tick makes the
    // plant's two substeps one exponential step of dt).
    const rvp::fieldsim::QuadPlantParams p;
    const auto frac = [&](double u) {
      const double c = std::clamp(u, 0.0, 1.0);
      return (1 - p.thrust_expo) * c + p.thrust_expo * c * c;
    };
    const double dt = t.dt_s();
    const double gain_up = 1.0 - std::exp(-dt / p.motor_tau_up_s);
    const double gain_down = 1.0 - std::exp(-dt / p.motor_tau_down_s);
    auto aero_ned = [&](const test::TruthRow& r, double an, double ae, double ad, double rotor_sum) {
      const double cr = std::cos(r.euler[0]), sr = std::sin(r.euler[0]), cp = std::cos(r.euler[1]),
                   sp = std::sin(r.euler[1]), cy = std::cos(r.euler[2]), sy = std::sin(r.euler[2]);
      const double m[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                              {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                              {-sp, cp * sr, cp * cr}};
      const double air[3] = {an, ae, ad};
      double b[3];
      for (int i = 0; i < 3; ++i) b[i] = m[0][i] * air[0] + m[1][i] * air[1] + m[2][i] * air[2];
      const double speed = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
      const double q = 0.5 * p.air_density_kgm3 * speed;
      const double f[3] = {-p.rotor_drag_coeff * rotor_sum * b[0] - q * p.cda_xy_m2 * b[0],
                           -p.rotor_drag_coeff * rotor_sum * b[1] - q * p.cda_xy_m2 * b[1], -q * p.cda_z_m2 * b[2]};
      std::array<double, 3> out{};
      for (int i = 0; i < 3; ++i) out[static_cast<size_t>(i)] = (m[i][0] * f[0] + m[i][1] * f[1] + m[i][2] * f[2]) / p.mass_kg;
      return out;
    };
    std::vector<std::array<double, 2>> wind_force(truth.size());
    double ratio[4] = {0.0, 0.0, 0.0, 0.0};
    for (size_t k = 0; k < truth.size(); ++k) {
      const test::TruthRow& r = truth[k];
      const double v_ratio = r.battery_v / p.battery_ref_v;
      if (k > 0) {
        for (size_t i = 0; i < 4; ++i) {
          const double target = std::sqrt(frac(truth[k - 1].motor[i])) * truth[k - 1].battery_v / p.battery_ref_v;
          ratio[i] += (target - ratio[i]) * (target > ratio[i] ? gain_up : gain_down);
        }
      } else {
        for (size_t i = 0; i < 4; ++i) ratio[i] = std::sqrt(frac(r.motor[i])) * v_ratio;
      }
      const double rotor_sum = ratio[0] + ratio[1] + ratio[2] + ratio[3];
      const auto with = aero_ned(r, r.vel_ned[0] - r.wind_ned[0], r.vel_ned[1] - r.wind_ned[1], r.vel_ned[2] - r.wind_ned[2], rotor_sum);
      const auto without = aero_ned(r, r.vel_ned[0], r.vel_ned[1], r.vel_ned[2], rotor_sum);
      wind_force[k] = {with[0] - without[0], with[1] - without[1]};
    }
    for (size_t axis : {0u, 1u}) {
      double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, n = 0;
      for (size_t k = 0; k < truth.size(); ++k) {
        if (!ev.measured.valid[k]) continue;
        const double x = wind_force[k][axis];
        const double y = ev.measured.d[k][3 + axis] - ev.model[k][3 + axis];
        sx += x; sy += y; sxx += x * x; syy += y * y; sxy += x * y; n += 1;
      }
      const double corr = (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
      std::printf("seed %llu: wind force vs residual, axis %s: correlation %.3f over %.0f samples (accel bias removed %.3f %.3f %.3f)\n",
                  static_cast<unsigned long long>(seed), axis == 0 ? "N" : "E", corr, n, ev.measured.accel_bias_body[0],
                  ev.measured.accel_bias_body[1], ev.measured.accel_bias_body[2]);
      EXPECT_GE(corr, 0.8) << (axis == 0 ? "north" : "east") << ", seed " << seed;
    }
  }
}

// Issue 4's rover yaw figure: 0.934 with the previous model (hard speed floor max(|v_f|, 0.5), no
// fade term, regressors not passed through the centred difference's response). Its measured
// limits (truth signals swapped into these traces, diagnosis only): the estimator's forward-speed
// error (sd 0.035 m/s) through the stiff c_r·r/v̄ damping (truth speed: 0.964) and the turn
// entries at speed (all states true: 0.978). Now 0.954. Step by step (exploratory fits at a fixed
// steering lag of 0.02 s): the model side filtered like the differenced measurement 0.942, the
// soft v̄ 0.944, the saturating-tyre fade c_s·κ³ 0.955. Fitted on these held-out drives
// themselves (an oracle) the model reaches 0.962 (the previous structure, same filtering: 0.951).
// Those figures are from before the vehicle's sensor calibration (compass and accelerometer
// offsets, f59306d/2dc4bd7 and their series); with it the estimated states are better: 0.964
// here, 0.971 over six held-out calm drives (turns 101/103/105, steps 102/104/106; before the
// calibration 0.935), the previous structure 0.949 / 0.950 (README).
TEST(RoverSysid, HeldOutAccelerationsExplainedPerAxis) {
  const StateStats& s = rover().held_out_stats;
  std::printf("%s", format_report(rover().model, s, "held-out").c_str());
  for (int i : {3, 4}) EXPECT_GE(s.r2[static_cast<size_t>(i)], 0.95) << "linear accel " << state_name(i);
  EXPECT_GE(s.r2[11], 0.95) << "yaw acceleration";
}

TEST(RoverSysid, SteeringGainMatchesTheBicycleGeometry) {
  // Steady turn of a kinematic bicycle: r = v·tan(δ)/L ≈ v·δ_max·s/L for steering s. The model's
  // steady state is r = (k_str/c_r)·v·s / (1 + (c_u/c_r)·v²), whose low-speed limit is the
  // kinematic one, so k_str/c_r ≙ δ_max/L (small angles; within 15 %). The understeer term must
  // damp (c_u > 0).
  const rvp::fieldsim::RoverPlantParams p;
  const auto& c = rover().model.rover;
  const double equiv = p.steer_max_deg * 3.14159265358979323846 / 180.0 / (p.lf_m + p.lr_m);
  const double ratio = static_cast<double>(c.steer_yaw_accel_radps2 / c.yaw_damping_mps2);
  const double understeer = static_cast<double>(c.understeer_damping_per_m / c.yaw_damping_mps2);
  std::printf("k_str/c_r %.4f vs bicycle %.4f; c_u/c_r %.4f s2/m2; lateral damping %.4f; throttle lag %.3f steer lag %.3f\n",
              ratio, equiv, understeer, static_cast<double>(c.lateral_damping_per_s),
              static_cast<double>(c.throttle_lag_s), static_cast<double>(c.steer_lag_s));
  EXPECT_NEAR(ratio, equiv, 0.15 * equiv);
  EXPECT_GT(understeer, 0.0);
  EXPECT_GE(c.lateral_damping_per_s, 0.0f);
}

// Static accelerometer calibration (measured_derivative.hpp) on a synthetic trace: a vehicle
// standing level before arming reads (0, 0, −g) + bias; fewer than 0.5 s of still ticks, or a
// vehicle moving while disarmed, gives no correction.
TEST(Sysid, StaticAccelBiasIsTheLevelGroundReadingMinusGravity) {
  ProfileTrace t;
  t.vehicle = rvp::proto::VEHICLE_QUAD;
  t.rate_hz = 400;
  const double bias[3] = {0.12, -0.07, 0.05};
  for (int k = 0; k < 600; ++k) {
    ProfileSample s;
    s.t_us = static_cast<uint64_t>(k) * 2500u;
    s.armed = k >= 400;
    const double noise = 0.04 * ((k % 7) - 3) / 3.0;  // zero-mean over each 7 ticks
    s.accel_mps2[0] = static_cast<float>(bias[0] + noise);
    s.accel_mps2[1] = static_cast<float>(bias[1] - noise);
    s.accel_mps2[2] = static_cast<float>(-9.80665 + bias[2] + noise);
    if (s.armed) s.accel_mps2[0] = 3.0f;  // armed ticks never enter the calibration
    t.samples.push_back(s);
  }
  size_t n = 0;
  std::array<double, 3> b = static_accel_bias(t, &n);
  EXPECT_EQ(n, 400u);
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(b[i], bias[i], 2e-3) << i;
  const MeasuredDerivative m = measure_derivative(t);
  EXPECT_NEAR(m.accel_bias_body[0], bias[0], 2e-3);
  // The rover's vertical axis is not calibrated.
  t.vehicle = rvp::proto::VEHICLE_ROVER;
  t.rate_hz = 50;
  EXPECT_EQ(static_accel_bias(t)[2], 0.0);
  EXPECT_NEAR(static_accel_bias(t)[1], bias[1], 2e-3);
  // A moving vehicle is not standing still: 150 still ticks at 400 Hz are < 0.5 s.
  t.vehicle = rvp::proto::VEHICLE_QUAD;
  t.rate_hz = 400;
  for (int k = 150; k < 400; ++k) t.samples[static_cast<size_t>(k)].est.vel_ned_mps[0] = 1.0f;
  b = static_accel_bias(t, &n);
  EXPECT_EQ(n, 150u);
  EXPECT_EQ(b[0], 0.0);
  EXPECT_EQ(b[1], 0.0);
}

TEST(Sysid, IdentificationIsDeterministic) {
  const SysidOutcome again = run_sysid(quad_request());
  EXPECT_EQ(serialize_deterministic(again.file), serialize_deterministic(quad().file));
  EXPECT_EQ(again.model.digest, quad().model.digest);
  const SysidOutcome rover_again = run_sysid(rover_request());
  EXPECT_EQ(serialize_deterministic(rover_again.file), serialize_deterministic(rover().file));
}

TEST(Sysid, EmaxIsPositiveForUsedStatesOnly) {
  for (int i = 0; i < 12; ++i) EXPECT_GT(quad().model.e_max[i], 0.0f) << state_name(i);
  for (int i = 0; i < 12; ++i) {
    const bool used = rvp::core::model::model_uses_state(rvp::core::model::ModelVehicle::kRover, i);
    if (used) EXPECT_GT(rover().model.e_max[i], 0.0f) << state_name(i);
    else EXPECT_EQ(rover().model.e_max[i], 0.0f) << state_name(i);
  }
}

TEST(Sysid, WrongVehicleTraceIsRejectedByName) {
  SysidRequest r = quad_request();
  r.fit.push_back(rover_request().fit[0]);
  try {
    (void)run_sysid(r);
    FAIL() << "a rover trace was accepted for a quad model";
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle=rover, expected vehicle=quad"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rvp::sysid
