// AdaptiveLogger at the ring: what it records, when, and that nothing non-finite and no event is
// lost. Portable (host + Cortex-A7): inspects ring records by kind, time and count; the decoded
// contents are checked on the host in tests/host_tools/logfile/.
#include "core/logger/adaptive_logger.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "core/proto/log_records.hpp"
#include "tests/core/logger/model_trajectory.hpp"

namespace rvp::core {
namespace {

using rvp::test::ModelTrajectory;

constexpr auto kState = static_cast<uint8_t>(pb::RecordKind::kState);
constexpr auto kDist = static_cast<uint8_t>(pb::RecordKind::kDisturbance);
constexpr auto kRaw = static_cast<uint8_t>(pb::RecordKind::kRawSensors);
constexpr auto kEvent = static_cast<uint8_t>(pb::RecordKind::kEvent);
constexpr auto kBoot = static_cast<uint8_t>(pb::RecordKind::kBoot);

struct Popped {
  uint8_t kind;
  Lane lane;
  uint64_t t_us;
  GapInfo gap;
};

void drain(LoggerRing& ring, std::vector<Popped>* out, uint32_t max = 0xffffffffu) {
  RingRecord r;
  for (uint32_t n = 0; n < max && ring.try_pop(r); ++n) {
    Popped p{r.kind, r.lane, r.t_us, GapInfo{}};
    if (r.lane == Lane::kGap) p.gap = LoggerRing::gap_of(r);
    out->push_back(p);
  }
}

uint32_t count(const std::vector<Popped>& v, uint8_t kind) {
  uint32_t n = 0;
  for (const Popped& p : v) n += (p.lane != Lane::kGap && p.kind == kind) ? 1u : 0u;
  return n;
}

SensorFrame frame_at(uint64_t t_us) {
  SensorFrame f{};
  f.t_us = t_us;
  f.imu.accel_body_mps2[2] = -9.8f;
  f.gps.fresh = (t_us / 2500u) % 40u == 0u;  // 10 Hz
  f.gps.has_fix = true;
  f.gps.num_sats = 12;
  f.baro.fresh = (t_us / 2500u) % 8u == 0u;  // 50 Hz
  return f;
}

Event mode_event(uint64_t t_us, uint8_t from, uint8_t to) {
  Event e{};
  e.t_us = t_us;
  e.kind = EventKind::kModeChange;
  e.mode_change.old_mode = from;
  e.mode_change.new_mode = to;
  e.mode_change.reason = EventReason::kCommand;
  return e;
}

TEST(AdaptiveLogger, StateRecordsComeAtExactlyTheBaseRate) {
  for (const uint32_t rate : {400u, 50u}) {
    LoggerRing ring;
    const LoggerModel m = rate == 400u ? rvp::test::synthetic_quad_model() : rvp::test::synthetic_rover_model();
    AdaptiveLoggerConfig cfg;
    cfg.loop_rate_hz = rate;
    AdaptiveLogger logger(ring, m, cfg);
    ModelTrajectory v(m, rate);
    std::vector<Popped> out;
    const uint32_t ticks = rate * 30u;  // 30 s
    for (uint32_t t = 0; t < ticks; ++t) {
      logger.tick(v.t_us(), frame_at(v.t_us()), v.state(), v.command());
      drain(ring, &out);
      v.advance();
    }
    std::vector<uint64_t> times;
    for (const Popped& p : out) {
      if (p.kind == kState && p.lane == Lane::kState) times.push_back(p.t_us);
    }
    ASSERT_EQ(times.size(), 60u) << rate;  // 2 Hz, first tick included
    for (size_t i = 0; i < times.size(); ++i) EXPECT_EQ(times[i], i * 500000u) << rate;
  }
}

TEST(AdaptiveLogger, SteadyDisturbanceIsLoggedOnceThenHeld) {
  // The vehicle is the model plus a constant force: after the first sample the replayer's
  // prediction (model + held d^) is exact, so alpha drops to ~0 and no more samples are due.
  LoggerRing ring;
  LoggerModel m = rvp::test::synthetic_quad_model();
  for (float& e : m.e_max) e = 1e-4f;  // tight: any unexplained change shows
  AdaptiveLoggerConfig cfg;
  AdaptiveLogger logger(ring, m, cfg);
  ModelTrajectory v(m, 400);
  v.set_disturbance(1.5f, -0.7f, 0.4f, 0.3f, 0.0f, -0.2f);
  std::vector<Popped> out;
  for (uint32_t t = 0; t < 2000; ++t) {
    if (t == 1000) v.set_disturbance(1.5f, 0.7f, 0.4f, 0.3f, 0.0f, -0.2f);  // a gust from the east
    logger.tick(v.t_us(), frame_at(v.t_us()), v.state(), v.command());
    drain(ring, &out);
    v.advance();
  }
  std::vector<uint64_t> dist_t;
  for (const Popped& p : out) {
    if (p.kind == kDist) dist_t.push_back(p.t_us);
  }
  // Tick 1 (first estimate, held 0) and the tick whose step carried the change (tick 1001).
  ASSERT_EQ(dist_t.size(), 2u);
  EXPECT_EQ(dist_t[0], 2500u);
  EXPECT_EQ(dist_t[1], 1001u * 2500u);
  const AdaptiveLoggerDiagnostics d = logger.diagnostics();
  EXPECT_EQ(d.alpha_histogram[kAlphaHistogramBins - 1], 2u);
  EXPECT_GE(d.alpha_histogram[0], 1990u);
}

TEST(AdaptiveLogger, RawSensorsFollowTheConfiguredRecord) {
  for (const bool with_state : {false, true}) {
    LoggerRing ring;
    const LoggerModel m = rvp::test::synthetic_quad_model();
    AdaptiveLoggerConfig cfg;
    cfg.alpha_min = 0.25f;  // every 4th tick a disturbance sample
    cfg.raw_sensors_with_state = with_state;
    AdaptiveLogger logger(ring, m, cfg);
    ModelTrajectory v(m, 400);
    std::vector<Popped> out;
    for (uint32_t t = 0; t < 4000; ++t) {
      logger.tick(v.t_us(), frame_at(v.t_us()), v.state(), v.command());
      drain(ring, &out);
      v.advance();
    }
    const uint32_t raw = count(out, kRaw) - logger.diagnostics().raw_splits;
    EXPECT_EQ(raw, with_state ? count(out, kState) : count(out, kDist)) << with_state;
    EXPECT_EQ(count(out, kState), 20u);
  }
}

TEST(AdaptiveLogger, EveryEventReachesTheLogWhileTheLowerLanesAreSaturated) {
  LoggerRing ring;
  const LoggerModel m = rvp::test::synthetic_quad_model();
  AdaptiveLoggerConfig cfg;
  cfg.alpha_min = 1.0f;  // a disturbance + raw-sensor sample every tick
  AdaptiveLogger logger(ring, m, cfg);
  ModelTrajectory v(m, 400);
  std::vector<Popped> out;
  uint32_t events = 0;
  std::vector<uint64_t> event_t;
  for (uint32_t t = 0; t < 8000; ++t) {
    if (t % 5u == 0u) {
      logger.on_event(mode_event(v.t_us(), static_cast<uint8_t>(t % 3u), static_cast<uint8_t>((t + 1u) % 3u)));
      event_t.push_back(v.t_us());
      ++events;
    }
    logger.tick(v.t_us(), frame_at(v.t_us()), v.state(), v.command());
    // A slow writer: one record per tick against ~3.2 produced.
    drain(ring, &out, 1);
    v.advance();
  }
  drain(ring, &out);
  logger.tick(v.t_us(), frame_at(v.t_us()), v.state(), v.command());  // publishes the last gap
  drain(ring, &out);
  const AdaptiveLoggerDiagnostics d = logger.diagnostics();
  ASSERT_GT(d.refused[kDist] + d.refused[kRaw], 1000u);  // really saturated
  EXPECT_EQ(d.refused[kEvent], 0u);
  EXPECT_EQ(count(out, kBoot), 1u);
  ASSERT_EQ(count(out, kEvent), events);
  std::vector<uint64_t> got;
  for (const Popped& p : out) {
    if (p.lane == Lane::kEvent && p.kind == kEvent) got.push_back(p.t_us);
  }
  EXPECT_EQ(got, event_t);  // in order, none lost
  // The gap records account exactly for every refused record.
  uint32_t gap_dist = 0, gap_raw = 0, gap_state = 0;
  for (const Popped& p : out) {
    if (p.lane != Lane::kGap) continue;
    gap_dist += p.gap.dropped[kDist];
    gap_raw += p.gap.dropped[kRaw];
    gap_state += p.gap.dropped[kState];
    EXPECT_EQ(p.gap.dropped[kEvent], 0u);
  }
  EXPECT_EQ(gap_dist, d.refused[kDist]);
  EXPECT_EQ(gap_raw, d.refused[kRaw]);
  EXPECT_EQ(gap_state, d.refused[kState]);
  EXPECT_EQ(count(out, kDist) + d.refused[kDist], d.pushed[kDist] + d.refused[kDist]);
}

TEST(AdaptiveLogger, NonFiniteInputsAreCountedAndNeverLogged) {
  LoggerRing ring;
  const LoggerModel m = rvp::test::synthetic_quad_model();
  AdaptiveLoggerConfig cfg;
  cfg.alpha_min = 1.0f;
  AdaptiveLogger logger(ring, m, cfg);
  ModelTrajectory v(m, 400);
  std::vector<Popped> out;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<uint64_t> bad_state_t, bad_raw_t;
  for (uint32_t t = 0; t < 1000; ++t) {
    VehicleState s = v.state();
    ActuatorCommand u = v.command();
    SensorFrame f = frame_at(v.t_us());
    if (t % 97u == 13u) {
      s.vel_ned_mps[1] = nan;
      bad_state_t.push_back(v.t_us());
    } else if (t % 97u == 40u) {
      u.motor[2] = inf;
      bad_state_t.push_back(v.t_us());
    } else if (t == 200u) {
      s.pos_ned_m[0] = nan;  // also a State-record tick (200 = 0.5 s)
      bad_state_t.push_back(v.t_us());
    }
    if (t % 101u == 7u) {
      f.imu.gyro_body_radps[0] = -inf;
      bad_raw_t.push_back(v.t_us());
    }
    logger.tick(v.t_us(), f, s, u);
    drain(ring, &out);
    v.advance();
  }
  const AdaptiveLoggerDiagnostics d = logger.diagnostics();
  EXPECT_EQ(d.nonfinite_state_ticks, bad_state_t.size());
  EXPECT_EQ(d.nonfinite_raw_ticks, bad_raw_t.size());
  for (const Popped& p : out) {
    for (uint64_t t : bad_state_t) {
      if (p.t_us == t) {
        EXPECT_NE(p.kind, kState) << t;
        EXPECT_NE(p.kind, kDist) << t;
      }
    }
    for (uint64_t t : bad_raw_t) {
      if (p.t_us == t) {
        EXPECT_NE(p.kind, kRaw) << t;
      }
    }
  }
  // The observer restarts after a bad tick; logging resumes (alpha_min = 1: every valid tick).
  EXPECT_GT(count(out, kDist), 1000u - 3u * bad_state_t.size());
}

TEST(AdaptiveLogger, EventFloatsAreSanitised) {
  LoggerRing ring;
  const LoggerModel m = rvp::test::synthetic_quad_model();
  AdaptiveLogger logger(ring, m, AdaptiveLoggerConfig{});
  Event e{};
  e.kind = EventKind::kParamSet;
  std::strncpy(e.param_set.name, "ATC_RAT_RLL_P", sizeof e.param_set.name - 1);
  e.param_set.old_value = std::numeric_limits<float>::quiet_NaN();
  e.param_set.new_value = std::numeric_limits<float>::infinity();
  logger.on_event(e);
  EXPECT_EQ(logger.diagnostics().nonfinite_event_values, 2u);
  std::vector<Popped> out;
  drain(ring, &out);
  EXPECT_EQ(count(out, kEvent), 1u);
}

}  // namespace
}  // namespace rvp::core
