// Pid: integrator limit, anti-windup, derivative filter, feed-forward.
#include "core/control/pid.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rvp::core {
namespace {

constexpr float kDt = 0.0025f;

TEST(Pid, IntegratorIsClampedToImax) {
  Pid pid;
  PidGains g;
  g.i = 10.0f;
  g.imax = 0.5f;
  pid.set_gains(g);
  for (int i = 0; i < 4000; ++i) (void)pid.update(1.0f, 0.0f, kDt);
  EXPECT_FLOAT_EQ(pid.i_term(), 0.5f);
  for (int i = 0; i < 4000; ++i) (void)pid.update(-1.0f, 0.0f, kDt);
  EXPECT_FLOAT_EQ(pid.i_term(), -0.5f);
}

TEST(Pid, SaturationFreezesIntegratorInThatDirectionOnly) {
  Pid pid;
  PidGains g;
  g.i = 1.0f;
  g.imax = 1.0f;
  pid.set_gains(g);
  for (int i = 0; i < 100; ++i) (void)pid.update(1.0f, 0.0f, kDt, /*limit_pos=*/true, false);
  EXPECT_FLOAT_EQ(pid.i_term(), 0.0f);
  for (int i = 0; i < 100; ++i) (void)pid.update(-1.0f, 0.0f, kDt, true, false);
  EXPECT_LT(pid.i_term(), 0.0f);
}

TEST(Pid, DerivativeFilterSmoothsAStep) {
  PidGains g;
  g.d = 1.0f;
  Pid raw, filt;
  g.filt_d_hz = 0.0f;
  raw.set_gains(g);
  g.filt_d_hz = 5.0f;
  filt.set_gains(g);
  (void)raw.update(0.0f, 0.0f, kDt);
  (void)filt.update(0.0f, 0.0f, kDt);
  const float out_raw = raw.update(1.0f, 0.0f, kDt);
  const float out_filt = filt.update(1.0f, 0.0f, kDt);
  EXPECT_NEAR(out_raw, 1.0f / kDt, 1.0f);
  EXPECT_GT(out_filt, 0.0f);
  EXPECT_LT(out_filt, 0.1f * out_raw);
}

TEST(Pid, FeedForwardScalesTarget) {
  Pid pid;
  PidGains g;
  g.ff = 0.3f;
  pid.set_gains(g);
  EXPECT_FLOAT_EQ(pid.update(2.0f, 2.0f, kDt), 0.6f);
  EXPECT_FLOAT_EQ(pid.ff_term(), 0.6f);
}

TEST(Pid, ProportionalOnError) {
  Pid pid;
  PidGains g;
  g.p = 0.135f;
  pid.set_gains(g);
  EXPECT_FLOAT_EQ(pid.update(1.0f, 0.0f, kDt), 0.135f);
  pid.reset();
  EXPECT_FLOAT_EQ(pid.update(0.0f, 1.0f, kDt), -0.135f);
}

}  // namespace
}  // namespace rvp::core
