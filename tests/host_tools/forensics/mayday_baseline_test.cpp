// MAYDAY-style back-trace on synthetic controller traces: which controller it blames, when, and
// what its code region holds. The traces are built so the expected answer follows from the
// definition (first abnormal controller along the dependency chain), not from a recorded run.
#include "host_tools/forensics/mayday_baseline.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rvp::forensics {
namespace {

using rvp::fieldsim::Controller;
using rvp::fieldsim::ControllerSample;

constexpr double kRate_hz = 100.0;

// 40 s of small noise-like errors on every controller; `disturb` may raise some after t.
template <typename F>
std::vector<ControllerSample> trace(F disturb) {
  std::vector<ControllerSample> v;
  for (int k = 0; k < 40 * static_cast<int>(kRate_hz); ++k) {
    ControllerSample s;
    s.t_s = k / kRate_hz;
    s.active = s.t_s >= 2.0;
    for (int c = 0; c < rvp::fieldsim::kControllerCount; ++c) {
      s.error[static_cast<size_t>(c)] = static_cast<float>(0.02 * (1.0 + std::sin(0.7 * k + c)));
    }
    disturb(&s);
    v.push_back(s);
  }
  return v;
}

float& err(ControllerSample* s, Controller c) { return s->error[static_cast<size_t>(c)]; }

TEST(MaydayBaseline, BlamesTheControllerWhoseErrorTurnedAbnormalFirst) {
  // The velocity loop starts to oscillate at 30 s; position and attitude follow at 31 s.
  const auto t = trace([](ControllerSample* s) {
    if (s->t_s >= 30.0) err(s, Controller::kVelocity) = static_cast<float>(2.0 * std::fabs(std::sin(8.0 * s->t_s)) + 0.5);
    if (s->t_s >= 31.0) {
      err(s, Controller::kPosition) = 1.5f;
      err(s, Controller::kAttitude) = 0.4f;
    }
  });
  const MaydayResult m = mayday_baseline(t, false, 35.0);
  ASSERT_TRUE(m.root.has_value());
  EXPECT_EQ(*m.root, Controller::kVelocity);
  EXPECT_NEAR(m.onset_s, 30.0, 0.02);
  // The rate loop stayed normal.
  ASSERT_EQ(m.traced.size(), 4u);
  EXPECT_TRUE(m.traced[1].abnormal);
  EXPECT_FALSE(m.traced[3].abnormal);
}

TEST(MaydayBaseline, OnATieTheUpstreamControllerWhereTheDeviationShowsIsBlamed) {
  const auto t = trace([](ControllerSample* s) {
    if (s->t_s >= 30.0) err(s, Controller::kPosition) = err(s, Controller::kVelocity) = 3.0f;
  });
  const MaydayResult m = mayday_baseline(t, false, 33.0);
  ASSERT_TRUE(m.root.has_value());
  EXPECT_EQ(*m.root, Controller::kPosition);
}

TEST(MaydayBaseline, AnEarlyTransientThatEndedLongBeforeTheAccidentIsNotTheOnset) {
  const auto t = trace([](ControllerSample* s) {
    if (s->t_s >= 25.0 && s->t_s < 26.0) err(s, Controller::kRate) = 5.0f;  // over by 26 s
    if (s->t_s >= 32.0) err(s, Controller::kPosition) = err(s, Controller::kVelocity) = err(s, Controller::kAttitude) =
        err(s, Controller::kRate) = 5.0f;
  });
  const MaydayResult m = mayday_baseline(t, false, 34.0);
  ASSERT_TRUE(m.root.has_value());
  EXPECT_NEAR(m.onset_s, 32.0, 0.02);
}

TEST(MaydayBaseline, BlamesNoneOnlyWhenNoControllerIsAbnormalAtTheAccident) {
  const auto t = trace([](ControllerSample*) {});
  EXPECT_FALSE(mayday_baseline(t, false, 35.0).root.has_value());
  // Abnormal only at the bottom of the graph (a rate-loop corruption the outer loops absorb).
  const auto deep = trace([](ControllerSample* s) {
    if (s->t_s >= 30.0) err(s, Controller::kRate) = 5.0f;
  });
  const MaydayResult m = mayday_baseline(deep, false, 35.0);
  ASSERT_TRUE(m.root.has_value());
  EXPECT_EQ(*m.root, Controller::kRate);
}

TEST(MaydayBaseline, RoverSpeedLoopCorruptedFirstIsBlamed) {
  const auto t = trace([](ControllerSample* s) {
    if (s->t_s >= 29.0) err(s, Controller::kSpeed) = 2.0f;
    if (s->t_s >= 30.0) err(s, Controller::kNavigation) = err(s, Controller::kSteering) = 2.0f;
  });
  const MaydayResult m = mayday_baseline(t, true, 35.0);
  ASSERT_TRUE(m.root.has_value());
  EXPECT_EQ(*m.root, Controller::kSpeed);
  EXPECT_NEAR(m.onset_s, 29.0, 0.02);
}

TEST(MaydayBaseline, CodeRegionsHoldTheirArduPilotParameters) {
  EXPECT_TRUE(mayday_region_owns(Controller::kVelocity, "PSC_VELXY_P"));
  EXPECT_FALSE(mayday_region_owns(Controller::kPosition, "PSC_VELXY_P"));
  EXPECT_TRUE(mayday_region_owns(Controller::kPosition, "PSC_POSXY_P"));
  EXPECT_TRUE(mayday_region_owns(Controller::kRate, "ATC_RAT_RLL_D"));
  EXPECT_TRUE(mayday_region_owns(Controller::kAttitude, "ANGLE_MAX"));
  EXPECT_TRUE(mayday_region_owns(Controller::kNavigation, "NAVL1_PERIOD"));
  EXPECT_TRUE(mayday_region_owns(Controller::kSpeed, "WP_SPEED"));
  EXPECT_FALSE(mayday_region_owns(Controller::kNavigation, "WP_SPEED"));
  EXPECT_TRUE(mayday_region_owns(Controller::kSteering, "ATC_STR_RAT_P"));
  EXPECT_FALSE(mayday_region_owns(Controller::kRate, "CRASH_ANGLE"));
  // Copter's angular-acceleration limits vs the rover's speed-loop acceleration limit.
  EXPECT_TRUE(mayday_region_owns(Controller::kAttitude, "ATC_ACCEL_R_MAX"));
  EXPECT_FALSE(mayday_region_owns(Controller::kAttitude, "ATC_ACCEL_MAX"));
  EXPECT_TRUE(mayday_region_owns(Controller::kSpeed, "ATC_ACCEL_MAX"));
  EXPECT_FALSE(mayday_region_owns(Controller::kSpeed, "ATC_ACCEL_R_MAX"));
}

}  // namespace
}  // namespace rvp::forensics
