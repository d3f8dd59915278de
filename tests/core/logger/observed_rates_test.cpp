// ObservedRates and the deviation that decides the logging rate (observed_rates.hpp,
// step_deviation.hpp ShadowPrediction): gyro white noise must not drive alpha, a change of the
// disturbance must. Vehicle = the on-board model plus a known disturbance (model_trajectory.hpp);
// the measured body rates carry deterministic white noise of 0.003 rad/s rms, the field
// simulator's gyro noise order.
#include "core/logger/observed_rates.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/logger/disturbance_observer.hpp"
#include "core/logger/rate_policy.hpp"
#include "tests/core/logger/model_trajectory.hpp"

namespace rvp::core {
namespace {

using rvp::test::ModelTrajectory;

constexpr float kGyroRms = 0.003f;

class WhiteNoise {
 public:
  // Uniform in [-a, a] with a = sqrt(3) * rms (xorshift: deterministic on every target).
  float next() {
    x_ ^= x_ << 13;
    x_ ^= x_ >> 17;
    x_ ^= x_ << 5;
    return 1.7320508f * kGyroRms * (static_cast<float>(x_ & 0xffffu) / 32768.0f - 1.0f);
  }

 private:
  uint32_t x_ = 2463534242u;
};

VehicleState with_gyro_noise(VehicleState s, WhiteNoise& n) {
  for (float& w : s.rates_body_radps) w += n.next();
  return s;
}

TEST(ObservedRates, GainIsTheTickOverTheTimeConstantClampedToOne) {
  EXPECT_FLOAT_EQ(ObservedRates(0.0025f).gain(), 0.0025f / kObservedRateTau_s);
  EXPECT_FLOAT_EQ(ObservedRates(0.1f).gain(), 1.0f);
}

TEST(ObservedRates, FollowsWhatModelAndHeldDisturbancePredictWithoutLag) {
  const LoggerModel m = rvp::test::synthetic_quad_model();
  ModelTrajectory v(m, 400);
  v.set_disturbance(0.0f, 0.0f, 0.0f, 0.8f, -0.6f, 0.3f);
  HeldDisturbance held{};
  held.ang_accel_body_radps2[0] = 0.8f;
  held.ang_accel_body_radps2[1] = -0.6f;
  held.ang_accel_body_radps2[2] = 0.3f;
  model::CommandLag lag = model::quad_command_lag(m.quad, v.dt_s());
  ObservedRates obs(v.dt_s());
  VehicleState prev = obs.observe(v.state(), nullptr, held);
  for (int t = 0; t < 800; ++t) {
    const ActuatorCommand z = lag.push(v.command());
    v.advance();
    const VehicleState d = model::quad_derivative(m.quad, prev, z);
    prev = obs.observe(v.state(), d.rates_body_radps, held);
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(prev.rates_body_radps[i], v.state().rates_body_radps[i], 1e-5f) << t;
    EXPECT_EQ(prev.euler_rad[0], v.state().euler_rad[0]);  // only the rates are replaced
  }
}

TEST(ObservedRates, AveragesWhiteGyroNoise) {
  ObservedRates obs(0.0025f);
  const float zero[3] = {};
  WhiteNoise n;
  VehicleState s{};
  double raw2 = 0.0, obs2 = 0.0;
  (void)obs.observe(with_gyro_noise(s, n), nullptr, HeldDisturbance{});
  for (int t = 0; t < 20000; ++t) {
    const VehicleState r = with_gyro_noise(s, n);
    const VehicleState o = obs.observe(r, zero, HeldDisturbance{});
    const auto rw = static_cast<double>(r.rates_body_radps[0]);
    const auto ow = static_cast<double>(o.rates_body_radps[0]);
    raw2 += rw * rw;
    obs2 += ow * ow;
  }
  // First-order filter: rms ratio sqrt(g / (2 - g)) = 0.23 at g = 0.1.
  const auto g = static_cast<double>(obs.gain());
  EXPECT_NEAR(std::sqrt(obs2 / raw2), std::sqrt(g / (2.0 - g)), 0.03);
}

// Eq. 5 alpha of the observer's E^i with an E_max of the order sysid profiles (rates 0.02 rad/s,
// ~7x the gyro noise; the other states' E_max large: this trajectory has no noise in them).
float alpha_of(const float* e) {
  float e_max[kLoggedStateCount];
  for (float& x : e_max) x = 1.0f;
  for (int i = 9; i < 12; ++i) e_max[i] = 0.02f;
  return adaptive_alpha(e, e_max);
}

// A logged steady disturbance with gyro noise keeps alpha low; the same shadow compared with the
// raw gyro (the definition before observed_rates.hpp) sits at the noise floor. Then a step of the
// angular disturbance (0.5 rad/s^2, unlogged) drives alpha to 1 within a bounded number of ticks.
TEST(ObservedRates, SteadyDisturbanceLogsLittleAndADisturbanceStepRaisesAlpha) {
  const LoggerModel m = rvp::test::synthetic_quad_model();
  DisturbanceObserver obs(m, 400);
  ModelTrajectory v(m, 400);
  v.set_disturbance(0.5f, -0.3f, 0.2f, 0.6f, -0.4f, 0.2f);
  model::CommandLag lag = model::quad_command_lag(m.quad, v.dt_s());
  ShadowPrediction raw_shadow(model::ModelVehicle::kQuad);  // anchored at the raw states
  PhaseAccumulator phase;
  FixedRateSchedule state_records(400, kDefaultStateRateMhz);
  WhiteNoise noise;
  VehicleState s = with_gyro_noise(v.state(), noise);
  (void)obs.update(s, v.command());
  raw_shadow.anchor(s);
  (void)state_records.step();
  double sum_alpha = 0.0, sum_raw_alpha = 0.0;
  int n = 0, samples = 0;
  for (int t = 1; t <= 1200; ++t) {  // 3 s
    const ActuatorCommand z = lag.push(v.command());
    v.advance();
    s = with_gyro_noise(v.state(), noise);
    const DisturbanceEstimate d = obs.update(s, v.command());
    raw_shadow.advance(model::quad_derivative(m.quad, raw_shadow.state(), z), obs.held(), v.dt_s());
    float raw_e[kStepStateCount];
    raw_shadow.deviation(s, raw_e);
    const float alpha = alpha_of(d.pred_err);
    if (t > 400) {  // after the first held samples have converged
      sum_alpha += static_cast<double>(alpha);
      sum_raw_alpha += static_cast<double>(alpha_of(raw_e));
      ++n;
    }
    const bool sample = phase.step(alpha);
    if (sample) {
      obs.hold(d);
      ++samples;
    }
    if (state_records.step() && !sample) obs.anchor();
    if (sample || (t % 200) == 0) raw_shadow.anchor(s);
  }
  const double mean_alpha = sum_alpha / n, mean_raw_alpha = sum_raw_alpha / n;
  EXPECT_LT(mean_alpha, 0.1) << "gyro noise drives alpha";
  EXPECT_GT(mean_raw_alpha, 0.2) << "the raw-gyro reference should sit at the noise floor";
  EXPECT_LT(mean_alpha, 0.5 * mean_raw_alpha);
  EXPECT_LT(samples, 1200 / 8) << "a steady, logged disturbance needs few samples";

  // The step: the replayer holds the old disturbance; re-anchor here (as a State record would)
  // and log nothing, so alpha follows the unlogged drift alone.
  v.set_disturbance(0.5f, -0.3f, 0.2f, 1.1f, -0.4f, 0.2f);
  obs.anchor();
  int ticks_to_one = -1;
  for (int t = 1; t <= 200 && ticks_to_one < 0; ++t) {
    v.advance();
    const DisturbanceEstimate d = obs.update(with_gyro_noise(v.state(), noise), v.command());
    if (alpha_of(d.pred_err) >= 1.0f) ticks_to_one = t;
  }
  // Unfiltered, 0.5 rad/s^2 drifts to E_max = 0.02 rad/s in 16 ticks; the filter adds ~tau (10
  // ticks at 400 Hz) of lag on an unpredicted change.
  EXPECT_GT(ticks_to_one, 0) << "a disturbance step never raised alpha to 1";
  EXPECT_LE(ticks_to_one, 40);
}

}  // namespace
}  // namespace rvp::core
