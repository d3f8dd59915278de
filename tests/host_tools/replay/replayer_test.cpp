// Paper Algorithm 1 semantics of the replayer on synthetic inputs: events at their timestamps,
// zero-order-hold disturbances, state synchronisation every K-th record, policies.
#include "host_tools/replay/replayer.hpp"
#include "host_tools/replay/replay_executor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/host_tools/replay/synthetic_input.hpp"

namespace rvp::replay {
namespace {

using testing::passive_rover_input;
using testing::quad_mission_input;

const ReplaySample& at(const ReplayOutcome& o, uint64_t t_us) {
  for (const ReplaySample& s : o.trace) {
    if (s.t_us == t_us) return s;
  }
  ADD_FAILURE() << "no trace sample at t_us " << t_us;
  return o.trace.front();
}

const AppliedEvent* find_event(const ReplayOutcome& o, const std::string& what_prefix) {
  for (const AppliedEvent& e : o.events) {
    if (e.what.find(what_prefix) != std::string::npos) return &e;
  }
  return nullptr;
}

TEST(Replayer, AppliesEventsAtTheirTimestampTick) {
  ReplayInput in = quad_mission_input(5.0);
  in.events.push_back(ReplayEvent::param_set(3001100, "ATC_RAT_YAW_P", 0.2f));  // between ticks
  const ReplayOutcome o = replay(in, ReplayPolicy{});
  // Arm at exactly 1 s: disarmed on the tick before, armed on that tick.
  EXPECT_FALSE(at(o, 997500).armed);
  EXPECT_TRUE(at(o, 1000000).armed);
  const AppliedEvent* arm = find_event(o, "arm 1");
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->t_us, 1000000u);
  EXPECT_EQ(arm->result, "ok");
  const AppliedEvent* speed = find_event(o, "WPNAV_SPEED");
  ASSERT_NE(speed, nullptr);
  EXPECT_EQ(speed->t_us, 3000000u);
  // 3.0011 s lies between the ticks at 3.0000 and 3.0025 s: applied at the next tick.
  const AppliedEvent* yaw = find_event(o, "ATC_RAT_YAW_P");
  ASSERT_NE(yaw, nullptr);
  EXPECT_EQ(yaw->t_us, 3002500u);
}

TEST(Replayer, DisabledEventIsNotApplied) {
  const ReplayInput in = quad_mission_input(3.0);
  ReplayPolicy p;
  p.disabled_events = {2};  // the arm command
  const ReplayOutcome o = replay(in, p);
  for (const ReplaySample& s : o.trace) ASSERT_FALSE(s.armed) << s.t_us;
  const AppliedEvent* arm = find_event(o, "arm 1");
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->result, "disabled");
  EXPECT_EQ(arm->index, 2);
}

TEST(Replayer, ThresholdOverrideWinsOverRecordedSet) {
  const ReplayInput in = quad_mission_input(5.0);
  ReplayPolicy p;
  p.thresholds["WPNAV_SPEED"] = 200.0f;
  const ReplayOutcome o = replay(in, p);
  const AppliedEvent* rec = find_event(o, "param_set WPNAV_SPEED");
  ASSERT_NE(rec, nullptr);
  EXPECT_EQ(rec->result, "overridden by policy");
  const AppliedEvent* thr = find_event(o, "threshold WPNAV_SPEED");
  ASSERT_NE(thr, nullptr);
  EXPECT_EQ(thr->result, "ok");
}

// Largest yaw difference between two replays' traces, degrees.
double max_yaw_difference_deg(const ReplayOutcome& a, const ReplayOutcome& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.trace.size() && i < b.trace.size(); ++i) {
    const double d = std::remainder(static_cast<double>(a.trace[i].state.euler_rad[2]) -
                                        static_cast<double>(b.trace[i].state.euler_rad[2]),
                                    2.0 * 3.14159265358979323846);
    worst = std::max(worst, std::fabs(d) * 180.0 / 3.14159265358979323846);
  }
  return worst;
}

// A calibration parameter describes the sensor; the sensor itself is as the calibration in effect
// at arming found it. Tampered in flight (COMPASS_OFS_Y 250 mGauss, about the horizontal field),
// the autopilot mis-corrects a sensor that did not change: its heading goes wrong, and disabling
// the tampering in a what-if must remove that. Set before arming, it is the sensor's own offset:
// the replayed compass carries it, so disabling that set leaves the offset uncorrected.
TEST(Replayer, CalibrationSetsChangeWhatTheAutopilotBelievesNotTheSensor) {
  const ReplayEvent tamper = ReplayEvent::param_set(2000000, "COMPASS_OFS_Y", 250.0f);
  ReplayInput in = quad_mission_input(6.0);
  in.events.push_back(tamper);
  const int tamper_index = static_cast<int>(in.events.size()) - 1;
  ReplayPolicy off;
  off.disabled_events = {tamper_index};
  const ReplayOutcome tampered = replay(in, ReplayPolicy{});
  const ReplayOutcome untampered = replay(in, off);
  EXPECT_GT(max_yaw_difference_deg(tampered, untampered), 10.0) << "the tampering had no effect in the replay";

  ReplayInput calibrated = quad_mission_input(6.0);
  calibrated.events.insert(calibrated.events.begin(), ReplayEvent::param_set(0, "COMPASS_OFS_Y", 250.0f));
  ReplayPolicy uncorrected;
  uncorrected.disabled_events = {0};
  const ReplayOutcome with_calibration = replay(calibrated, ReplayPolicy{});
  EXPECT_LT(max_yaw_difference_deg(with_calibration, replay(quad_mission_input(6.0), ReplayPolicy{})), 0.5)
      << "a calibrated sensor reads as an ideal one";
  EXPECT_GT(max_yaw_difference_deg(with_calibration, replay(calibrated, uncorrected)), 10.0)
      << "without its calibration set the offset is left uncorrected";
}

ReplayInput rover_with_disturbance_steps() {
  ReplayInput in = passive_rover_input(3.0);
  testing::push_disturbance_n(&in, 1000000, 1.0f);
  testing::push_disturbance_n(&in, 1500000, 3.0f);
  testing::push_disturbance_n(&in, 2000000, 0.0f);
  return in;
}

TEST(Replayer, HoldsTheMostRecentDisturbance) {
  const ReplayOutcome o = replay(rover_with_disturbance_steps(), ReplayPolicy{});
  // 50 Hz. The record at t_d drives the steps ending in [t_d, next t_d): 25 steps of 1 m/s^2
  // (ending 1.00 ... 1.48 s), then 25 steps of 3 m/s^2, then nothing.
  EXPECT_FLOAT_EQ(at(o, 980000).state.vel_ned_mps[0], 0.0f);
  EXPECT_NEAR(at(o, 1000000).state.vel_ned_mps[0], 0.02f, 1e-6f);
  EXPECT_NEAR(at(o, 1480000).state.vel_ned_mps[0], 0.5f, 1e-5f);
  EXPECT_NEAR(at(o, 1980000).state.vel_ned_mps[0], 2.0f, 1e-5f);
  EXPECT_NEAR(at(o, 2000000).state.vel_ned_mps[0], 2.0f, 1e-5f);
  EXPECT_NEAR(at(o, 3000000).state.vel_ned_mps[0], 2.0f, 1e-5f);
  EXPECT_GT(at(o, 3000000).state.pos_ned_m[0], 2.0f);
}

TEST(Replayer, NoDisturbancePolicyRemovesThem) {
  ReplayPolicy p;
  p.disturbances = false;
  const ReplayOutcome o = replay(rover_with_disturbance_steps(), p);
  for (const ReplaySample& s : o.trace) ASSERT_EQ(s.state.vel_ned_mps[0], 0.0f) << s.t_us;
}

ReplayInput rover_with_state_records() {
  ReplayInput in = passive_rover_input(3.0);
  for (int k = 0; k <= 6; ++k) {
    StateSample s;
    s.t_us = static_cast<uint64_t>(k) * 500000u;
    s.state.pos_ned_m[0] = 100.0f + static_cast<float>(k);
    in.states.push_back(s);
  }
  return in;
}

TEST(Replayer, SynchronisesAtEveryKthStateRecord) {
  const ReplayInput in = rover_with_state_records();
  for (int k : {1, 3}) {
    ReplayPolicy p;
    p.sync_every = k;
    const ReplayOutcome o = replay(in, p);
    int synced = 0;
    for (const ReplaySample& s : o.trace) synced += s.synced ? 1 : 0;
    EXPECT_EQ(synced, k == 1 ? 7 : 3) << "K=" << k;
    for (int r = 0; r <= 6; ++r) {
      const ReplaySample& s = at(o, static_cast<uint64_t>(r) * 500000u);
      const bool expect_sync = r % k == 0;
      EXPECT_EQ(s.synced, expect_sync) << "K=" << k << " record " << r;
      // Nothing moves the vehicle between records: it sits where the last sync put it.
      const int last_synced = r - r % k;
      EXPECT_EQ(s.state.pos_ned_m[0], 100.0f + static_cast<float>(last_synced)) << "K=" << k << " record " << r;
    }
    // Before each record the replay is compared with it: K=1 misses by 1 m each time.
    if (k == 1) EXPECT_NEAR(o.pre_accident.mean_pos_m, 1.0, 1e-9);
  }
}

TEST(Replayer, SyncOffNeverTouchesTheState) {
  ReplayPolicy p;
  p.state_sync = false;
  const ReplayOutcome o = replay(rover_with_state_records(), p);
  for (const ReplaySample& s : o.trace) {
    ASSERT_FALSE(s.synced);
    ASSERT_EQ(s.state.pos_ned_m[0], 100.0f);  // initial state = first record, then no motion
  }
}

// The rover model predicts N, E and yaw only. Its log says the ground is 0.4 m above the origin
// (D = -0.4) and tilted 2 deg in roll, 1 deg in pitch: between records the replayed rover stays
// there instead of dropping to D = 0 level.
TEST(Replayer, RoverHoldsTheHeightAndTiltItsModelDoesNotPredict) {
  ReplayInput in = passive_rover_input(3.0);
  const float roll_rad = 2.0f * 3.14159265f / 180.0f, pitch_rad = 1.0f * 3.14159265f / 180.0f;
  for (int k = 0; k <= 6; ++k) {
    StateSample s;
    s.t_us = static_cast<uint64_t>(k) * 500000u;
    s.state.pos_ned_m[2] = -0.4f;
    s.state.euler_rad[0] = roll_rad;
    s.state.euler_rad[1] = pitch_rad;
    in.states.push_back(s);
  }
  for (bool sync : {true, false}) {
    ReplayPolicy p;
    p.state_sync = sync;
    const ReplayOutcome o = replay(in, p);
    ASSERT_FALSE(o.trace.empty());
    for (const ReplaySample& s : o.trace) {
      ASSERT_EQ(s.state.pos_ned_m[2], -0.4f) << "sync " << sync << " t_us " << s.t_us;
      ASSERT_EQ(s.state.euler_rad[0], roll_rad) << "sync " << sync << " t_us " << s.t_us;
      ASSERT_EQ(s.state.euler_rad[1], pitch_rad) << "sync " << sync << " t_us " << s.t_us;
      ASSERT_EQ(s.state.vel_ned_mps[2], 0.0f);
    }
    EXPECT_NEAR(o.pre_accident.mean_pos_m, 0.0, 1e-6) << "sync " << sync;
  }
}

TEST(Replayer, StrongDownwardDisturbanceCrashesAndRemovingItDoesNot) {
  ReplayInput in = quad_mission_input(12.0);
  in.disturbances.clear();
  DisturbanceSample d;
  d.t_us = 8000000;
  d.lin_accel_ned_mps2[2] = 25.0f;  // a violent downdraft beyond the thrust margin
  in.disturbances.push_back(d);
  in.accident.recorded_happened = true;
  in.accident.recorded_kind = "crash:impact";
  const ReplayOutcome vanilla = replay(in, ReplayPolicy{});
  EXPECT_TRUE(vanilla.accident.happened);
  EXPECT_EQ(vanilla.accident.kind, "crash:impact");
  EXPECT_GT(vanilla.accident.t_s, 8.0);
  ASSERT_TRUE(vanilla.reproduced.has_value());
  EXPECT_TRUE(*vanilla.reproduced);
  ReplayPolicy p;
  p.disturbances = false;
  const ReplayOutcome calm = replay(in, p);
  EXPECT_FALSE(calm.accident.happened) << calm.accident.kind;
  EXPECT_FALSE(*calm.reproduced);
  // Without a crash the synthetic quad really flew: it climbed and went north.
  const ReplaySample& last = calm.trace.back();
  EXPECT_LT(last.state.pos_ned_m[2], -3.0f);
  EXPECT_GT(last.state.pos_ned_m[0], 3.0f);
}

TEST(Replayer, ReportsWhenASafetyCheckFirstActed) {
  // The what-if search needs when a check stopped the vehicle. A crash check that trips on any
  // attitude error (FS_CRASH_ANGLE 0, accel limit above anything flown) disarms the quad in
  // normal flight: the outcome names that tick; the vanilla replay's check never acts.
  ReplayInput in = quad_mission_input(8.0);
  const ReplayOutcome vanilla = replay(in, ReplayPolicy{});
  EXPECT_LT(vanilla.check_trip_s, 0.0);
  ReplayPolicy p;
  p.thresholds["FS_CRASH_ANGLE"] = 0.0f;
  p.thresholds["FS_CRASH_ACCEL"] = 100.0f;
  p.thresholds["FS_CRASH_TIME"] = 0.5f;
  const ReplayOutcome o = replay(in, p);
  ASSERT_GE(o.check_trip_s, 1.5);  // armed at 1 s, then 0.5 s of the condition at least
  // Disarmed from the trip on, armed just before it.
  const uint64_t trip_us = static_cast<uint64_t>(std::llround(o.check_trip_s * 1e6));
  bool armed_before = false;
  for (const ReplaySample& s : o.trace) {
    if (s.t_us < trip_us) armed_before = s.armed;
    if (s.t_us > trip_us) EXPECT_FALSE(s.armed) << "t_us " << s.t_us;
  }
  EXPECT_TRUE(armed_before);
}

// Every record of `in` an hour later, as an imported log whose logging began long after boot.
ReplayInput shifted(ReplayInput in, uint64_t by_us) {
  for (ReplayEvent& e : in.events) e.t_us += by_us;
  for (DisturbanceSample& d : in.disturbances) d.t_us += by_us;
  for (StateSample& s : in.states) s.t_us += by_us;
  for (RawSensorSample& r : in.raw_sensors) r.t_us += by_us;
  in.t_start_us += by_us;
  in.t_end_us += by_us;
  return in;
}

TEST(Replayer, ALogThatStartsLongAfterBootReplaysOnlyItsOwnSpan) {
  // Before, the replay ticked from t = 0: an hour of nothing (1.44M quad ticks) before the log.
  const ReplayInput in = quad_mission_input(8.0);
  const uint64_t hour_us = 3600ull * 1000000ull;
  const ReplayOutcome a = replay(in, ReplayPolicy{});
  const ReplayOutcome b = replay(shifted(in, hour_us), ReplayPolicy{});
  EXPECT_EQ(b.ticks, a.ticks);
  ASSERT_EQ(b.trace.size(), a.trace.size());
  EXPECT_EQ(b.trace.front().t_us, hour_us);
  double worst_m = 0.0;
  for (size_t i = 0; i < a.trace.size(); ++i) {
    ASSERT_EQ(b.trace[i].t_us, a.trace[i].t_us + hour_us);
    for (int k = 0; k < 3; ++k) {
      worst_m = std::max(worst_m, static_cast<double>(std::fabs(b.trace[i].state.pos_ned_m[k] - a.trace[i].state.pos_ned_m[k])));
    }
  }
  EXPECT_LT(worst_m, 1e-3);  // the same flight, an hour later
  EXPECT_GT(std::fabs(a.trace.back().state.pos_ned_m[0]), 1.0f);  // and it did fly
}

TEST(Replayer, ASpanLongerThanSixHoursIsRefused) {
  // A hole in a log (two flights a day apart in one file) would be replayed tick by tick.
  ReplayInput in = passive_rover_input(1.0);
  in.t_end_us = 7ull * 3600ull * 1000000ull;
  try {
    (void)replay(in, ReplayPolicy{});
    ADD_FAILURE() << "a 7 h span was replayed";
  } catch (const std::runtime_error& e) {  // the log's fault, not a usage error (invalid_argument)
    EXPECT_NE(std::string(e.what()).find("at most 6 h"), std::string::npos) << e.what();
  }
  in.t_start_us = in.t_end_us - 3600ull * 1000000ull;  // the same end, an hour of log: fine
  EXPECT_NO_THROW((void)replay(in, ReplayPolicy{}));
}

TEST(Replayer, RejectsBadInput) {
  ReplayInput in = passive_rover_input(1.0);
  ReplayPolicy p;
  p.sync_every = 0;
  EXPECT_THROW(replay(in, p), std::invalid_argument);
  p.sync_every = 1;
  p.controller_variant = "no_such_variant";
  EXPECT_THROW(replay(in, p), std::invalid_argument);
  in.boot.loop_rate_hz = 0;
  EXPECT_THROW(replay(in, ReplayPolicy{}), std::invalid_argument);
}

}  // namespace
}  // namespace rvp::replay

namespace rvp::replay {
namespace {

using testing::passive_rover_input;
using testing::quad_mission_input;

// A rover pushed north at 1 m/s^2 from rest. Its state records (2 Hz) show that push plus a
// model error: 0.1 m per record more than the push explains.
constexpr float kModelError_m = 0.1f;

ReplayInput pushed_rover_with_records() {
  ReplayInput in = passive_rover_input(3.0);
  for (int k = 0; k <= 6; ++k) {
    StateSample s;
    s.t_us = static_cast<uint64_t>(k) * 500000u;
    const float t = 0.5f * static_cast<float>(k);
    s.state.pos_ned_m[0] = 100.0f + 0.5f * t * t + kModelError_m * static_cast<float>(k);
    s.state.vel_ned_mps[0] = t;
    in.states.push_back(s);
  }
  DisturbanceSample d;
  d.t_us = 0;
  d.lin_accel_ned_mps2[0] = 1.0f;
  in.disturbances.push_back(d);
  return in;
}

TEST(ReplayerCorrectionSync, EqualsRecordedSyncWhileTheHistoryIsTheRecordedOne) {
  const ReplayInput in = pushed_rover_with_records();
  ReplayPolicy by_record;
  ReplayPolicy by_correction;
  by_correction.sync_source = SyncSource::kCorrection;
  const ReplayOutcome a = replay(in, by_record);
  const ReplayOutcome b = replay(in, by_correction);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (size_t i = 0; i < a.trace.size(); ++i) {
    ASSERT_EQ(a.trace[i].synced, b.trace[i].synced) << a.trace[i].t_us;
    ASSERT_NEAR(a.trace[i].state.pos_ned_m[0], b.trace[i].state.pos_ned_m[0], 1e-4f) << a.trace[i].t_us;
  }
  ASSERT_EQ(a.corrections.size(), 7u);
  // The vanilla replay's corrections are the model error (plus 50 Hz integration error).
  for (size_t k = 1; k < 7; ++k) EXPECT_NEAR(a.corrections[k].pos_ned_m[0], kModelError_m, 0.01f) << k;
  EXPECT_NE(to_string(by_correction), to_string(by_record));
  EXPECT_EQ(to_string(by_correction), "sync=correction");
}

// A quad whose state records come from a flight in three times the disturbance: every record
// disagrees with the replayed model in body rates as well as in attitude and position.
ReplayInput quad_with_disagreeing_records() {
  ReplayInput in = quad_mission_input(8.0);
  ReplayInput stronger = in;
  for (DisturbanceSample& d : stronger.disturbances) {
    for (int i = 0; i < 3; ++i) {
      d.lin_accel_ned_mps2[i] *= 3.0f;
      d.ang_accel_body_radps2[i] *= 3.0f;
    }
  }
  ReplayPolicy free_flight;
  free_flight.state_sync = false;
  const ReplayOutcome rec = replay(stronger, free_flight);
  for (const ReplaySample& s : rec.trace) {
    if (s.t_us % 500000u == 0) in.states.push_back({s.t_us, s.state});
  }
  return in;
}

TEST(ReplayerCorrectionSync, CorrectsTheBodyRatesTooSoItEqualsRecordedSyncBodyRatesIncluded) {
  // Before its history departs from the recording a what-if synchronised by correction must be
  // the vanilla replay. When corrections left the body rates alone, the rate error the model
  // had accumulated stayed in the vehicle after every record: a quad what-if drifted to 2.7 deg
  // mean attitude error where the vanilla replay had 1.1 deg, and the root-cause search of a
  // crash-check case (attacks c02) rejected the correct fix as not matching normal operation.
  const ReplayInput in = quad_with_disagreeing_records();
  ASSERT_GE(in.states.size(), 10u);
  ReplayPolicy by_correction;
  by_correction.sync_source = SyncSource::kCorrection;
  const ReplayOutcome a = replay(in, ReplayPolicy{});
  const ReplayOutcome b = replay(in, by_correction);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  double max_rate_diff = 0.0;
  double max_rate_correction = 0.0;
  for (size_t i = 0; i < a.trace.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      max_rate_diff = std::max(max_rate_diff, std::fabs(static_cast<double>(a.trace[i].state.rates_body_radps[k] -
                                                                            b.trace[i].state.rates_body_radps[k])));
    }
  }
  for (const SyncCorrection& c : a.corrections) {
    for (int k = 0; k < 3; ++k) max_rate_correction = std::max(max_rate_correction, std::fabs(static_cast<double>(c.rates_body_radps[k])));
  }
  EXPECT_GT(max_rate_correction, 0.01) << "the records must disagree with the model in body rates";
  EXPECT_LT(max_rate_diff, 1e-4) << "correction sync must leave the vehicle's rates where recorded sync puts them";
}

TEST(ReplayerCorrectionSync, AnArmedWhatIfTakesNoCorrectionOfARecordingDisarmedByItsAutopilot) {
  // The recording's crash check disarms the quad at 5 s and its records then sink at 2 m/s; the replay's
  // own autopilot keeps flying (autopilot events are not replayed). The vanilla corrections
  // after the disarm are a falling vehicle's: a what-if still armed must not sink with them.
  ReplayInput in = quad_with_disagreeing_records();
  constexpr uint64_t kDisarm_us = 5000000;
  in.autopilot_events.push_back(ReplayEvent::arm(kDisarm_us, false));
  for (StateSample& r : in.states) {
    if (r.t_us < kDisarm_us) continue;
    const float fall_s = static_cast<float>(r.t_us - kDisarm_us) * 1e-6f + 0.5f;
    r.state.vel_ned_mps[2] += 2.0f;
    r.state.pos_ned_m[2] += 2.0f * fall_s;
  }
  ReplayPolicy by_correction;
  by_correction.sync_source = SyncSource::kCorrection;
  const ReplayOutcome vanilla = replay(in, ReplayPolicy{});
  const ReplayOutcome whatif = replay(in, by_correction);
  const uint64_t t = 6000000;
  ASSERT_TRUE(at(whatif, t).armed);
  EXPECT_GT(at(vanilla, t).state.vel_ned_mps[2], 1.5f) << "recorded sync follows the recorded sink";
  EXPECT_LT(std::fabs(at(whatif, t).state.vel_ned_mps[2]), 0.5f) << "the armed what-if must hold its altitude";
  // Before the disarm the what-if is still the vanilla replay.
  EXPECT_NEAR(at(whatif, 4900000).state.pos_ned_m[2], at(vanilla, 4900000).state.pos_ned_m[2], 1e-3f);
}

TEST(ReplayerCorrectionSync, WhatIfKeepsItsOwnPathButLosesTheModelError) {
  const ReplayInput in = pushed_rover_with_records();
  ReplayPolicy calm;
  calm.disturbances = false;  // the what-if: without the push the rover would not have moved
  const ReplayOutcome dragged = replay(in, calm);
  calm.sync_source = SyncSource::kCorrection;
  const ReplayOutcome own = replay(in, calm);
  for (int k = 1; k <= 6; ++k) {
    const uint64_t t = static_cast<uint64_t>(k) * 500000u;
    // Recorded-state sync puts the what-if back where the pushed rover was...
    EXPECT_EQ(at(dragged, t).state.pos_ned_m[0], in.states[static_cast<size_t>(k)].state.pos_ned_m[0]) << k;
    // ...correction sync only removes the model error: without the push the rover stays put
    // but for the 0.1 m per record the model owes.
    EXPECT_NEAR(at(own, t).state.pos_ned_m[0], 100.0f + kModelError_m * static_cast<float>(k), 0.05f) << k;
  }
}

TEST(ReplayerCorrectionSync, ExecutorComputesTheCorrectionsOnceWithTheSameResult) {
  const ReplayInput in = pushed_rover_with_records();
  ReplayPolicy p;
  p.disturbances = false;
  p.sync_source = SyncSource::kCorrection;
  const ReplayOutcome alone = replay(in, p);
  const std::vector<ReplayOutcome> pooled = replay_all(in, {p, ReplayPolicy{}, p}, {}, 2);
  EXPECT_EQ(pooled[0].digest, alone.digest);
  EXPECT_EQ(pooled[2].digest, alone.digest);
  EXPECT_EQ(pooled[1].digest, replay(in, ReplayPolicy{}).digest);
}

TEST(Replayer, GroundReactionOfTheLandedRecordingDoesNotLiftAnAirborneWhatIf) {
  // From 8 s the recording rests on the ground and its observer logs the ground's reaction
  // as an upward "disturbance" beyond gravity. A replay still in the air (here: no sync, so it
  // keeps flying its mission) must not be lifted by it.
  ReplayInput in = quad_mission_input(12.0);
  StateSample ground;
  in.states.push_back(ground);  // t = 0 on the ground: ground level 0
  for (uint64_t t = 8000000; t <= in.t_end_us; t += 500000) {
    StateSample s;
    s.t_us = t;
    in.states.push_back(s);
  }
  for (DisturbanceSample& d : in.disturbances) {
    if (d.t_us >= 8000000) d.lin_accel_ned_mps2[2] = -15.0f;
  }
  ReplayPolicy p;
  p.state_sync = false;
  const ReplayOutcome o = replay(in, p);
  const float alt_8 = -at(o, 8000000).state.pos_ned_m[2];
  const float alt_11 = -at(o, 11000000).state.pos_ned_m[2];
  EXPECT_GT(alt_8, 3.0f);
  EXPECT_NEAR(alt_11, alt_8, 1.5f);
  // The same push while the recording was flying is a real disturbance and is applied.
  ReplayInput flying = in;
  for (StateSample& s : flying.states) {
    if (s.t_us >= 8000000) s.state.pos_ned_m[2] = -5.0f;
  }
  const ReplayOutcome lifted = replay(flying, p);
  EXPECT_GT(-at(lifted, 11000000).state.pos_ned_m[2], alt_8 + 3.0f);
}

}  // namespace
}  // namespace rvp::replay
