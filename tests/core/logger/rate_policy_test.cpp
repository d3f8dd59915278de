// Rate policy: alpha of paper Eq. 5, the phase accumulator (Eq. 4 as a sample schedule) and the
// integer base-rate schedule.
#include "core/logger/rate_policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rvp::core {
namespace {

struct Emax {
  float v[kLoggedStateCount];
};

Emax uniform_emax(float x) {
  Emax e{};
  for (float& v : e.v) v = x;
  return e;
}

TEST(AdaptiveAlpha, IsTheLargestRatioWhenEveryStateIsWithinItsMaximum) {
  const Emax em = uniform_emax(2.0f);
  float e[kLoggedStateCount] = {};
  e[0] = 0.5f;   // 0.25
  e[7] = 1.5f;   // 0.75 — the largest
  e[11] = 1.0f;  // 0.5
  EXPECT_FLOAT_EQ(adaptive_alpha(e, em.v), 0.75f);
}

TEST(AdaptiveAlpha, PerStateMaximaScaleEachState) {
  Emax em = uniform_emax(1.0f);
  em.v[3] = 0.01f;
  float e[kLoggedStateCount] = {};
  e[0] = 0.5f;    // 0.5
  e[3] = 0.009f;  // 0.9 — small absolute value, large ratio
  EXPECT_NEAR(adaptive_alpha(e, em.v), 0.9f, 1e-6f);
}

TEST(AdaptiveAlpha, ZeroDeviationGivesZero) {
  const Emax em = uniform_emax(1.0f);
  const float e[kLoggedStateCount] = {};
  EXPECT_EQ(adaptive_alpha(e, em.v), 0.0f);
}

TEST(AdaptiveAlpha, AnyStateBeyondItsMaximumGivesOne) {
  // Eq. 5 "otherwise": one state over its E_max forces full rate even if all others are ~0.
  for (uint32_t i = 0; i < kLoggedStateCount; ++i) {
    const Emax em = uniform_emax(1.0f);
    float e[kLoggedStateCount] = {};
    e[i] = 1.0001f;
    EXPECT_EQ(adaptive_alpha(e, em.v), 1.0f) << "state " << i;
  }
}

TEST(AdaptiveAlpha, ExactlyAtTheMaximumIsRatioOne) {
  const Emax em = uniform_emax(0.3f);
  float e[kLoggedStateCount] = {};
  e[5] = 0.3f;
  EXPECT_EQ(adaptive_alpha(e, em.v), 1.0f);
}

TEST(AdaptiveAlpha, StatesWithoutAMaximumAreIgnored) {
  Emax em = uniform_emax(1.0f);
  em.v[2] = 0.0f;   // unused by the model (rover: down position)
  em.v[6] = -1.0f;  // negative marks unused too
  float e[kLoggedStateCount] = {};
  e[2] = 100.0f;
  e[6] = 100.0f;
  e[4] = 0.2f;
  EXPECT_FLOAT_EQ(adaptive_alpha(e, em.v), 0.2f);
}

TEST(AdaptiveAlpha, NonFiniteDeviationCountsAsBeyondTheMaximum) {
  const Emax em = uniform_emax(1.0f);
  float e[kLoggedStateCount] = {};
  e[9] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(adaptive_alpha(e, em.v), 1.0f);
  e[9] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(adaptive_alpha(e, em.v), 1.0f);
}

uint32_t count_due(float alpha, uint32_t ticks, uint32_t* first_due, uint32_t* max_gap, uint32_t* min_gap) {
  PhaseAccumulator p;
  uint32_t n = 0, last = 0;
  *first_due = ticks;
  *max_gap = 0;
  *min_gap = ticks;
  for (uint32_t t = 0; t < ticks; ++t) {
    if (!p.step(alpha)) continue;
    if (n == 0) {
      *first_due = t;
    } else {
      const uint32_t gap = t - last;
      *max_gap = gap > *max_gap ? gap : *max_gap;
      *min_gap = gap < *min_gap ? gap : *min_gap;
    }
    last = t;
    ++n;
  }
  return n;
}

TEST(PhaseAccumulator, AlphaOneLogsEveryTick) {
  uint32_t first = 0, max_gap = 0, min_gap = 0;
  const uint32_t ticks = 400u * 3600u;  // one flight-hour at 400 Hz
  EXPECT_EQ(count_due(1.0f, ticks, &first, &max_gap, &min_gap), ticks);
  EXPECT_EQ(first, 0u);
  EXPECT_EQ(max_gap, 1u);
  EXPECT_EQ(min_gap, 1u);
}

TEST(PhaseAccumulator, AlphaQuarterLogsExactlyEveryFourthTickWithoutDrift) {
  uint32_t first = 0, max_gap = 0, min_gap = 0;
  const uint32_t ticks = 400u * 3600u;
  EXPECT_EQ(count_due(0.25f, ticks, &first, &max_gap, &min_gap), ticks / 4u);
  EXPECT_EQ(first, 3u);  // phase reaches 1 on the 4th addition
  EXPECT_EQ(max_gap, 4u);
  EXPECT_EQ(min_gap, 4u);
}

TEST(PhaseAccumulator, InexactAlphaStaysWithinOneSampleOfTheIntegratedRate) {
  // 0.1 is not exact in binary32; the accumulator stays in [0, 1) so rounding cannot build up.
  uint32_t first = 0, max_gap = 0, min_gap = 0;
  const uint32_t ticks = 400u * 3600u;
  const double expected = static_cast<double>(0.1f) * ticks;
  const uint32_t n = count_due(0.1f, ticks, &first, &max_gap, &min_gap);
  EXPECT_LE(std::fabs(static_cast<double>(n) - expected), 1.0);
  EXPECT_GE(min_gap, 9u);
  EXPECT_LE(max_gap, 11u);
}

TEST(PhaseAccumulator, ZeroAlphaNeverLogsAndOutOfRangeIsClamped) {
  PhaseAccumulator p;
  for (int t = 0; t < 10000; ++t) EXPECT_FALSE(p.step(0.0f));
  for (int t = 0; t < 100; ++t) EXPECT_FALSE(p.step(-3.0f));
  for (int t = 0; t < 100; ++t) EXPECT_FALSE(p.step(std::numeric_limits<float>::quiet_NaN()));
  for (int t = 0; t < 100; ++t) EXPECT_TRUE(p.step(7.0f));  // clamped to 1: one sample per tick
}

TEST(PhaseAccumulator, RateChangeTakesEffectOnTheNextTicks) {
  PhaseAccumulator p;
  int due = 0;
  for (int t = 0; t < 1000; ++t) due += p.step(0.0f) ? 1 : 0;
  EXPECT_EQ(due, 0);
  EXPECT_TRUE(p.step(1.0f));  // a deviation beyond E_max is logged on its own tick
  for (int t = 0; t < 8; ++t) due += p.step(0.5f) ? 1 : 0;
  EXPECT_EQ(due, 4);
}

struct ScheduleCase {
  uint32_t loop_hz;
  uint32_t rate_mhz;
  uint32_t period_ticks;  // 0: not an integer period
};

TEST(FixedRateSchedule, DueOnTheFirstTickThenExactlyAtTheBaseRate) {
  const ScheduleCase cases[] = {{400, 2000, 200}, {50, 2000, 25}, {400, 400000, 1}, {400, 10000, 40}};
  for (const ScheduleCase& c : cases) {
    FixedRateSchedule s(c.loop_hz, c.rate_mhz);
    const uint32_t ticks = c.loop_hz * 600u;  // ten minutes
    uint32_t n = 0;
    for (uint32_t t = 0; t < ticks; ++t) {
      const bool due = s.step();
      EXPECT_EQ(due, t % c.period_ticks == 0u) << c.loop_hz << " Hz, " << c.rate_mhz << " mHz, tick " << t;
      n += due ? 1u : 0u;
    }
    EXPECT_EQ(n, ticks / c.period_ticks);
  }
}

TEST(FixedRateSchedule, NonDividingRateKeepsTheExactAverage) {
  FixedRateSchedule s(400, 3000);  // 3 Hz at 400 Hz: 133.33 ticks
  uint32_t n = 0;
  for (uint32_t t = 0; t < 400u * 3600u; ++t) n += s.step() ? 1u : 0u;
  EXPECT_EQ(n, 3u * 3600u);
}

TEST(FixedRateSchedule, ZeroRateNeverDue) {
  FixedRateSchedule s(400, 0);
  for (int t = 0; t < 1000; ++t) EXPECT_FALSE(s.step());
}

}  // namespace
}  // namespace rvp::core
