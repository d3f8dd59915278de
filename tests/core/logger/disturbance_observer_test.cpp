// DisturbanceObserver + step_deviation: Eq. 3 recovers a known disturbance exactly when the
// vehicle is the model itself, and E^i is measured against model + the held (logged) disturbance.
#include "core/logger/disturbance_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/logger/observed_rates.hpp"
#include "core/logger/step_deviation.hpp"
#include "tests/core/logger/model_trajectory.hpp"

namespace rvp::core {
namespace {

using rvp::test::ModelTrajectory;

TEST(DisturbanceObserver, FirstTickHasNoEstimate) {
  const LoggerModel m = rvp::test::synthetic_quad_model();
  DisturbanceObserver obs(m, 400);
  ModelTrajectory v(m, 400);
  EXPECT_FALSE(obs.update(v.state(), v.command()).valid);
  v.advance();
  EXPECT_TRUE(obs.update(v.state(), v.command()).valid);
}

TEST(DisturbanceObserver, RecoversAConstantForceOnTheModelsOwnTrajectory) {
  const LoggerModel m = rvp::test::synthetic_quad_model();
  DisturbanceObserver obs(m, 400);
  ModelTrajectory v(m, 400);
  v.set_disturbance(0.8f, -0.5f, 0.3f, 0.6f, -0.4f, 0.2f);
  const float want_lin[3] = {0.8f, -0.5f, 0.3f};
  const float want_ang[3] = {0.6f, -0.4f, 0.2f};
  (void)obs.update(v.state(), v.command());
  for (int t = 0; t < 1200; ++t) {  // 3 s
    v.advance();
    const DisturbanceEstimate d = obs.update(v.state(), v.command());
    ASSERT_TRUE(d.valid);
    for (int i = 0; i < 3; ++i) {
      // Float rounding of v(t) - v(t-1) scaled by 400: ~1e-4 at these speeds.
      ASSERT_NEAR(d.lin_accel_ned_mps2[i], want_lin[i], 2e-3f) << "tick " << t << " axis " << i;
      ASSERT_NEAR(d.ang_accel_body_radps2[i], want_ang[i], 2e-3f) << "tick " << t << " axis " << i;
    }
  }
}

TEST(DisturbanceObserver, NoDisturbanceGivesZeroOnTheModelsOwnTrajectory) {
  const LoggerModel m = rvp::test::synthetic_quad_model();
  DisturbanceObserver obs(m, 400);
  ModelTrajectory v(m, 400);
  (void)obs.update(v.state(), v.command());
  for (int t = 0; t < 800; ++t) {
    v.advance();
    const DisturbanceEstimate d = obs.update(v.state(), v.command());
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(d.lin_accel_ned_mps2[i], 0.0f, 2e-3f);
      ASSERT_NEAR(d.ang_accel_body_radps2[i], 0.0f, 2e-3f);
    }
    for (float e : d.pred_err) ASSERT_LT(e, 1e-5f);
  }
}

TEST(DisturbanceObserver, RecoversTheForceOnANoisyTrajectoryOnAverage) {
  const LoggerModel m = rvp::test::synthetic_quad_model();
  DisturbanceObserver obs(m, 400);
  ModelTrajectory v(m, 400);
  v.set_disturbance(1.2f, 0.4f, -0.6f, 0.0f, 0.0f, 0.3f);
  uint32_t x = 12345u;  // xorshift: deterministic measurement noise, no <random> ordering issues
  const auto noise = [&x](float amp) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return amp * (static_cast<float>(x & 0xffffu) / 32768.0f - 1.0f);
  };
  double sum_lin[3] = {}, sum_r = 0.0;
  int n = 0;
  (void)obs.update(v.state(), v.command());
  for (int t = 0; t < 4000; ++t) {  // 10 s
    v.advance();
    VehicleState measured = v.state();
    for (int i = 0; i < 3; ++i) {
      measured.vel_ned_mps[i] += noise(0.002f);
      measured.rates_body_radps[i] += noise(0.001f);
    }
    const DisturbanceEstimate d = obs.update(measured, v.command());
    for (int i = 0; i < 3; ++i) sum_lin[i] += static_cast<double>(d.lin_accel_ned_mps2[i]);
    sum_r += static_cast<double>(d.ang_accel_body_radps2[2]);
    ++n;
  }
  EXPECT_NEAR(sum_lin[0] / n, 1.2, 0.05);
  EXPECT_NEAR(sum_lin[1] / n, 0.4, 0.05);
  EXPECT_NEAR(sum_lin[2] / n, -0.6, 0.05);
  EXPECT_NEAR(sum_r / n, 0.3, 0.05);
}

TEST(DisturbanceObserver, DeviationIsAgainstTheHeldDisturbance) {
  // Before anything is logged the replayer holds 0, so a steady force shows as dt * |a| in the
  // velocity deviation; once that force is held the deviation is rounding only.
  const LoggerModel m = rvp::test::synthetic_quad_model();
  DisturbanceObserver obs(m, 400);
  ModelTrajectory v(m, 400);
  v.set_disturbance(2.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
  (void)obs.update(v.state(), v.command());
  v.advance();
  DisturbanceEstimate d = obs.update(v.state(), v.command());
  EXPECT_NEAR(d.pred_err[3], v.dt_s() * 2.0f, 2e-6f);  // vel N
  obs.hold(d);
  EXPECT_NEAR(obs.held().lin_accel_ned_mps2[0], 2.0f, 2e-3f);
  for (int t = 0; t < 400; ++t) {
    v.advance();
    d = obs.update(v.state(), v.command());
    ASSERT_LT(d.pred_err[3], 2e-6f) << t;
  }
  // A change of the force shows again: the held sample no longer predicts.
  v.set_disturbance(2.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f);
  v.advance();
  d = obs.update(v.state(), v.command());
  EXPECT_NEAR(d.pred_err[4], v.dt_s() * 1.0f, 2e-6f);  // vel E
  EXPECT_LT(d.pred_err[3], 2e-6f);
}

TEST(DisturbanceObserver, ResetKeepsTheHeldDisturbance) {
  const LoggerModel m = rvp::test::synthetic_quad_model();
  DisturbanceObserver obs(m, 400);
  ModelTrajectory v(m, 400);
  v.set_disturbance(0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f);
  (void)obs.update(v.state(), v.command());
  v.advance();
  obs.hold(obs.update(v.state(), v.command()));
  obs.reset();
  v.advance();
  EXPECT_FALSE(obs.update(v.state(), v.command()).valid);
  v.advance();
  const DisturbanceEstimate d = obs.update(v.state(), v.command());
  ASSERT_TRUE(d.valid);
  EXPECT_LT(d.pred_err[5], 2e-6f);  // the held 1 m/s^2 still predicts
}

TEST(DisturbanceObserver, RoverLeavesOutOfPlaneStatesAtZero) {
  const LoggerModel m = rvp::test::synthetic_rover_model();
  DisturbanceObserver obs(m, 50);
  ModelTrajectory v(m, 50);
  v.set_disturbance(0.3f, -0.2f, 0.0f, 0.0f, 0.0f, 0.1f);
  (void)obs.update(v.state(), v.command());
  for (int t = 0; t < 200; ++t) {
    v.advance();
    VehicleState s = v.state();
    s.pos_ned_m[2] = 0.5f;  // out-of-plane junk the rover model does not predict
    s.euler_rad[0] = 0.2f;
    const DisturbanceEstimate d = obs.update(s, v.command());
    ASSERT_NEAR(d.lin_accel_ned_mps2[0], 0.3f, 2e-3f);
    ASSERT_NEAR(d.lin_accel_ned_mps2[1], -0.2f, 2e-3f);
    ASSERT_NEAR(d.ang_accel_body_radps2[2], 0.1f, 2e-3f);
    EXPECT_EQ(d.lin_accel_ned_mps2[2], 0.0f);
    EXPECT_EQ(d.ang_accel_body_radps2[0], 0.0f);
    EXPECT_EQ(d.ang_accel_body_radps2[1], 0.0f);
    for (int i : {2, 5, 6, 7, 9, 10}) EXPECT_EQ(d.pred_err[i], 0.0f) << i;
  }
}

TEST(StepDeviation, HeldDisturbanceShiftsOnlyVelocityAndRatePredictions) {
  VehicleState prev{}, deriv{}, now{};
  prev.vel_ned_mps[0] = 1.0f;
  now.pos_ned_m[0] = 0.01f;   // = prev.pos + dt * vel with dt = 0.01
  now.vel_ned_mps[0] = 1.03f;  // 3 m/s^2 beyond the (zero) model derivative
  deriv.pos_ned_m[0] = 1.0f;
  HeldDisturbance held{};
  held.lin_accel_ned_mps2[0] = 1.0f;
  const StepDeviation s = step_deviation(model::ModelVehicle::kQuad, prev, deriv, now, held, 0.01f, 100.0f);
  EXPECT_NEAR(s.d.lin_accel_ned_mps2[0], 3.0f, 1e-4f);
  EXPECT_NEAR(s.e[3], 0.02f, 1e-6f);  // (3 - 1) * dt
  EXPECT_NEAR(s.e[0], 0.0f, 1e-7f);
}

TEST(StepDeviation, YawDeviationWrapsAcrossPi) {
  VehicleState prev{}, deriv{}, now{};
  prev.euler_rad[2] = 3.14f;
  now.euler_rad[2] = -3.14f;  // 0.0032 rad across the wrap
  const StepDeviation s = step_deviation(model::ModelVehicle::kQuad, prev, deriv, now, HeldDisturbance{}, 0.0025f, 400.0f);
  EXPECT_NEAR(s.e[8], 2.0f * 3.14159265f - 6.28f, 1e-5f);
}

// The observer evaluates the model once on the tick after a re-anchor (the shadow then sits at
// the observed s(t-1), where d^ needs the derivative anyway) and skips the one-step e[] diagnostic.
// Its output must be bit-identical to the plain definition: the model derivative at the observed
// s(t-1) (model-aided rates, observed_rates.hpp) for d^ (finite differences of the raw states) and
// for the rate filter, the shadow advanced with its own derivative evaluation every tick, anchored
// at and compared with the observed state. Noisy states (the shadow drifts away from s(t-1)) with
// holds and State-record anchors at irregular ticks.
TEST(DisturbanceObserver, SharedModelEvaluationIsBitIdenticalToTheDefinition) {
  const LoggerModel m = rvp::test::synthetic_quad_model();
  DisturbanceObserver obs(m, 400);
  ModelTrajectory v(m, 400);
  v.set_disturbance(0.5f, -0.3f, 0.2f, 1.0f, -2.0f, 0.5f);
  model::CommandLag lag = model::quad_command_lag(m.quad, v.dt_s());
  ShadowPrediction shadow(model::ModelVehicle::kQuad);
  ObservedRates observed(v.dt_s());
  HeldDisturbance held{};
  VehicleState prev{}, prev_obs{};
  ActuatorCommand prev_u{};
  float sum[6] = {};
  uint32_t n = 0;
  int fresh_ticks = 0;
  for (int t = 0; t < 1200; ++t) {
    VehicleState s = v.state();
    for (int i = 0; i < 3; ++i) {  // measurement noise: deterministic, different per state
      s.vel_ned_mps[i] += 0.01f * std::sin(0.37f * static_cast<float>(t * (i + 2)));
      s.rates_body_radps[i] += 0.02f * std::sin(0.91f * static_cast<float>(t * (i + 3)));
      s.euler_rad[i] += 0.001f * std::sin(0.53f * static_cast<float>(t * (i + 1)));
    }
    const DisturbanceEstimate est = obs.update(s, v.command());
    VehicleState o = t == 0 ? observed.observe(s, nullptr, held) : s;
    if (t > 0) {
      const ActuatorCommand z = lag.push(prev_u);
      const VehicleState deriv_prev = model::quad_derivative(m.quad, prev_obs, z);
      const StepDeviation dev = step_deviation(model::ModelVehicle::kQuad, prev, deriv_prev, s, held, v.dt_s(), 400.0f);
      o = observed.observe(s, deriv_prev.rates_body_radps, held);
      for (int i = 0; i < 3; ++i) {
        sum[i] += dev.d.lin_accel_ned_mps2[i];
        sum[3 + i] += dev.d.ang_accel_body_radps2[i];
      }
      n += 1u;
      const float inv_n = 1.0f / static_cast<float>(n);
      if (!shadow.anchored()) shadow.anchor(prev_obs);
      fresh_ticks += shadow.fresh() ? 1 : 0;
      shadow.advance(model::quad_derivative(m.quad, shadow.state(), z), held, v.dt_s());
      float e[kStepStateCount];
      shadow.deviation(o, e);
      ASSERT_TRUE(est.valid);
      for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(est.lin_accel_ned_mps2[i], sum[i] * inv_n) << t;
        ASSERT_EQ(est.ang_accel_body_radps2[i], sum[3 + i] * inv_n) << t;
      }
      for (uint32_t i = 0; i < kStepStateCount; ++i) ASSERT_EQ(est.pred_err[i], e[i]) << t << " " << i;
      if (t % 7 == 3 || (t > 600 && t % 2 == 0)) {  // a Disturbance sample: hold and re-anchor
        obs.hold(est);
        for (int i = 0; i < 3; ++i) {
          held.lin_accel_ned_mps2[i] = est.lin_accel_ned_mps2[i];
          held.ang_accel_body_radps2[i] = est.ang_accel_body_radps2[i];
        }
        for (float& x : sum) x = 0.0f;
        n = 0u;
        shadow.anchor(o);
      } else if (t % 50 == 0) {  // a State record: re-anchor only
        obs.anchor();
        shadow.anchor(o);
      }
    }
    prev = s;
    prev_obs = o;
    prev_u = v.command();
    v.advance();
  }
  EXPECT_GT(fresh_ticks, 300);   // the shared path ran
  EXPECT_LT(fresh_ticks, 1000);  // and so did the second evaluation
}

}  // namespace
}  // namespace rvp::core
