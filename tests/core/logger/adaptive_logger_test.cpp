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
  // prediction (model + held d^) is exact up to float rounding, so alpha drops to ~0 and (almost)
  // no more samples are due. A step change (gust) drives alpha up within ticks: the first sample
  // after it carries the mean since the last sample (still mostly the old force), so alpha stays
  // high and the next samples log the new force; then the prediction is exact again.
  LoggerRing ring;
  LoggerModel m = rvp::test::synthetic_quad_model();
  // dt * |a| per tick of unexplained acceleration: the gust moves vel E by 3.5e-3 m/s per tick
  // (alpha 0.35, 0.7, 1 ...); float rounding of the 0.5 s shadow stays ~1e-5 (alpha ~1e-3).
  for (float& e : m.e_max) e = 1e-2f;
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
    if (p.kind == kDist) dist_t.push_back(p.t_us / 2500u);  // tick index
  }
  // Tick 2 (alpha 0.375 + 0.75 crosses 1); then at most two samples while the model-aided rates
  // (observed_rates.hpp) settle: in the 2 ticks before the first sample they lagged the then
  // unheld angular force, and the shadow anchored there sees that lag decay over ~tau (measured:
  // ticks 16 and 58). Nothing more until the gust: its second tick (0.35 + 0.7) and tick 1004
  // (the new force; it is linear, so no rate settling); at most one rounding-driven sample in
  // the remaining ~1000 ticks.
  std::vector<uint64_t> settle, gust;
  for (uint64_t t : dist_t) {
    if (t > 2u && t < 100u) settle.push_back(t);
    if (t >= 100u) gust.push_back(t);
  }
  ASSERT_GE(dist_t.size(), 3u);
  EXPECT_EQ(dist_t[0], 2u);
  EXPECT_LE(settle.size(), 2u);
  ASSERT_GE(gust.size(), 2u);
  ASSERT_LE(gust.size(), 3u);
  EXPECT_EQ(gust[0], 1002u);
  EXPECT_EQ(gust[1], 1004u);
  const AdaptiveLoggerDiagnostics d = logger.diagnostics();
  EXPECT_LE(d.alpha_histogram[kAlphaHistogramBins - 1], 3u);
  EXPECT_GE(d.alpha_histogram[0], 1990u);
}

TEST(AdaptiveLogger, NoisyCalmFlightLogsDisturbanceAtALowRateAndAStepRaisesItToFullRate) {
  // Measurement noise (velocity 5 mm/s, gyro 5 mrad/s, uniform) on a calm model flight: the
  // per-tick deviation of the old definition was noise / E_max ~ 0.3 all the time (~120 Hz); the
  // shadow prediction does not accumulate noise, so with E_max at the size of a normal drift the
  // rate stays low. A 3 m/s^2 step disturbance then raises the rate to f_m (every tick) at once.
  LoggerRing ring;
  LoggerModel m = rvp::test::synthetic_quad_model();
  const float e_max[kLoggedStateCount] = {0.05f, 0.05f, 0.05f, 0.1f, 0.1f, 0.1f,
                                          0.02f, 0.02f, 0.02f, 0.1f, 0.1f, 0.1f};
  for (uint32_t i = 0; i < kLoggedStateCount; ++i) m.e_max[i] = e_max[i];
  AdaptiveLoggerConfig cfg;
  AdaptiveLogger logger(ring, m, cfg);
  ModelTrajectory v(m, 400);
  uint32_t x = 2463534242u;  // xorshift32: deterministic noise, drawn into locals
  const auto noise = [&x](float amp) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return amp * (static_cast<float>(x & 0xffffu) / 32768.0f - 1.0f);
  };
  std::vector<Popped> out;
  uint32_t calm = 0, step_window = 0, impact = 0;
  for (uint32_t t = 0; t < 4000; ++t) {
    if (t == 2000) v.set_disturbance(3.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
    if (t == 3000) v.set_disturbance(3.0f, 0.0f, 60.0f, 0.0f, 0.0f, 0.0f);  // an impact
    if (t == 3004) v.set_disturbance(3.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
    VehicleState s = v.state();
    for (int i = 0; i < 3; ++i) {
      const float nv = noise(0.005f);
      const float nw = noise(0.005f);
      s.vel_ned_mps[i] += nv;
      s.rates_body_radps[i] += nw;
    }
    const size_t before = out.size();
    logger.tick(v.t_us(), frame_at(v.t_us()), s, v.command());
    drain(ring, &out);
    for (size_t k = before; k < out.size(); ++k) {
      if (out[k].kind != kDist) continue;
      if (t >= 400 && t < 2000) ++calm;            // 4 s of calm flight after the first second
      if (t >= 2000 && t < 2040) ++step_window;    // the step's first 0.1 s
      if (t >= 3001 && t < 3003) ++impact;  // the impact's first two ticks in the state
    }
    v.advance();
  }
  // Measured 137 (34 Hz: noise / E_max ~ 0.05-0.1 here); alpha = 0.3 would give 480.
  EXPECT_LE(calm, 200u) << "calm flight: <= 50 Hz (1/8 of f_m) of disturbance samples";
  // The step's first tick moves vel N by dt * 3 = 7.5 mm/s beyond the prediction and it grows
  // every tick: alpha reaches 1 (f_m) within ticks; two samples log the new force (the first
  // carries the stale mean), after which the replayer predicts it and the rate falls again.
  EXPECT_GE(step_window, 2u) << "a step disturbance must raise the rate towards f_m at once";
  // An impact beyond E_max (vel D off by dt * 60 = 0.15 m/s > 0.1 in one tick): alpha = 1, every
  // tick is logged until a sample carries it (the first one holds the stale mean, the second the
  // impact itself); measured 5 samples in the 3 m/s^2 step's first 0.1 s.
  EXPECT_EQ(impact, 2u) << "beyond E_max: every tick (f_m) while unexplained";
  EXPECT_EQ(logger.diagnostics().alpha_max, 1.0f);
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

TEST(AdaptiveLogger, ARefusedDisturbanceSampleIsNotHeld) {
  // The replayer holds only what reached the log. While the writer is stalled (the bulk lane
  // full) a due sample is refused; the observer must keep holding the last LOGGED d^ (here none),
  // so the unexplained force keeps alpha high and the next free slot takes a sample at once.
  // Holding the refused d^ would make alpha ~0 (prediction "exact") and the force would reach
  // the log only by chance, if ever: the rate would drop exactly while data is being lost.
  LoggerRing ring;
  LoggerModel m = rvp::test::synthetic_quad_model();
  for (float& e : m.e_max) e = 1e-2f;  // as SteadyDisturbanceIsLoggedOnceThenHeld
  AdaptiveLoggerConfig cfg;
  AdaptiveLogger logger(ring, m, cfg);
  ModelTrajectory v(m, 400);
  v.set_disturbance(1.5f, -0.7f, 0.4f, 0.3f, 0.0f, -0.2f);
  const uint8_t filler[4] = {0, 0, 0, 0};
  for (uint32_t i = 0; i < LoggerRing::kBulkCapacity; ++i) {
    ASSERT_TRUE(ring.try_push(Lane::kBulk, kRaw, 0, filler, sizeof filler));
  }
  for (uint32_t t = 0; t < 200; ++t) {  // stalled: nothing drained
    logger.tick(v.t_us(), frame_at(v.t_us()), v.state(), v.command());
    v.advance();
  }
  const uint32_t refused = logger.diagnostics().refused[kDist];
  EXPECT_GE(refused, 50u) << "alpha fell after the first refused sample";
  std::vector<Popped> out;
  drain(ring, &out);
  out.clear();
  for (uint32_t t = 0; t < 4; ++t) {
    logger.tick(v.t_us(), frame_at(v.t_us()), v.state(), v.command());
    drain(ring, &out);
    v.advance();
  }
  EXPECT_GE(count(out, kDist), 1u) << "no sample right after the stall";
}

// Payload bytes of the RawSensors record the logger writes on the tick at `t`, or 0.
uint16_t raw_bytes_on(LoggerRing& ring, uint64_t t_us) {
  RingRecord r;
  uint16_t n = 0;
  while (ring.try_pop(r)) {
    if (r.lane != Lane::kGap && r.kind == kRaw && r.t_us == t_us) n = r.size_bytes;
  }
  return n;
}

TEST(AdaptiveLogger, ASlowSensorReadingRefusedByAFullRingGoesWithTheNextRecord) {
  // The GPS and baro are fresh on tick 0 of every 40 (frame_at), neither on tick 1. Unstalled,
  // tick 0's record carries them and tick 1's does not; when the writer stalls on tick 0 the
  // readings are still new to the log, so tick 1's record must carry them.
  const LoggerModel m = rvp::test::synthetic_quad_model();
  AdaptiveLoggerConfig cfg;
  cfg.alpha_min = 1.0f;  // a disturbance + raw-sensor sample every tick
  auto run = [&](bool stall_tick0, uint16_t* tick0_bytes, uint16_t* tick1_bytes) {
    LoggerRing ring;
    AdaptiveLogger logger(ring, m, cfg);
    ModelTrajectory v(m, 400);
    for (uint32_t t = 0; t < 40; ++t) {  // to the tick before the next GPS reading
      logger.tick(v.t_us(), frame_at(v.t_us()), v.state(), v.command());
      v.advance();
      (void)raw_bytes_on(ring, 0);  // drain
    }
    const uint8_t filler[4] = {0, 0, 0, 0};
    if (stall_tick0) {
      while (ring.try_push(Lane::kBulk, kRaw, 0, filler, sizeof filler)) {
      }
    }
    const uint64_t t0 = v.t_us();
    ASSERT_TRUE(frame_at(t0).gps.fresh && frame_at(t0).baro.fresh);
    logger.tick(t0, frame_at(t0), v.state(), v.command());
    v.advance();
    *tick0_bytes = raw_bytes_on(ring, t0);
    const uint64_t t1 = v.t_us();
    ASSERT_FALSE(frame_at(t1).gps.fresh || frame_at(t1).baro.fresh);
    logger.tick(t1, frame_at(t1), v.state(), v.command());
    *tick1_bytes = raw_bytes_on(ring, t1);
    if (stall_tick0) {
      EXPECT_GE(logger.diagnostics().refused[kRaw], 1u);
    }
  };
  uint16_t with_gps = 0, without_gps = 0, stalled0 = 0, after_stall = 0;
  run(false, &with_gps, &without_gps);
  ASSERT_GT(with_gps, without_gps) << "tick 0's record carries GPS + baro";
  run(true, &stalled0, &after_stall);
  EXPECT_EQ(stalled0, 0u) << "refused";
  EXPECT_EQ(after_stall, with_gps) << "the refused GPS + baro readings are in the next record";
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
