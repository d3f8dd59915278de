// The non-spoofing search against synthetic replay functions whose root cause is known.
#include "host_tools/forensics/root_cause_search.hpp"

#include <gtest/gtest.h>

#include <mutex>
#include <set>

#include "host_tools/forensics/parallel_for.hpp"

namespace rvp::forensics {
namespace {

std::vector<EventCandidate> ten_updates() {
  std::vector<EventCandidate> ev;
  for (int i = 0; i < 10; ++i) ev.push_back({2.0 * i, "update " + std::to_string(i)});
  return ev;
}

using VerdictFn = std::function<ReplayVerdict(const WhatIfConfig&)>;

// A BatchReplayFn over a per-configuration function, run on `threads` threads, counting how
// often each configuration is replayed.
struct SyntheticReplayer {
  VerdictFn fn;
  unsigned threads = 2;
  std::mutex mu;
  std::map<WhatIfConfig, int> replays;

  BatchReplayFn batch() {
    return [this](const std::vector<WhatIfConfig>& cs) {
      std::vector<ReplayVerdict> out(cs.size());
      parallel_for(cs.size(), threads, [&](size_t i) {
        out[i] = fn(cs[i]);
        std::lock_guard<std::mutex> lock(mu);
        ++replays[cs[i]];
      });
      return out;
    };
  }
};

bool on(const WhatIfConfig& c, size_t i) { return c.disabled[i] == 0; }

TEST(RootCauseSearch, SingleTamperedUpdateAmongTen) {
  // Event 4 is the tampered gain; the accident needs it and the disturbance (the gust).
  // Disabling event 0 (a mission-relevant update) changes normal operation.
  SyntheticReplayer rep;
  rep.fn = [](const WhatIfConfig& c) {
    ReplayVerdict v;
    v.accident = on(c, 4) && c.disturbances;
    v.normal_matched = on(c, 0);
    return v;
  };
  const RootCauseResult r = search_root_cause(ten_updates(), {}, rep.batch());
  ASSERT_EQ(r.verdict, RootCauseVerdict::kRootCause);
  ASSERT_EQ(r.minimal.size(), 1u);
  EXPECT_EQ(r.minimal[0].disabled_events, (std::vector<size_t>{4}));
  EXPECT_TRUE(r.disturbance_off_avoids);
  // Seeded with single flips and stopped when stable: a handful of generations, not the cap.
  EXPECT_LT(r.replays, 80u);
  for (const auto& kv : rep.replays) EXPECT_EQ(kv.second, 1) << "a configuration was replayed twice";
  EXPECT_EQ(r.replays, rep.replays.size());
}

TEST(RootCauseSearch, TwoUpdatesThatMustBothBeDisabled) {
  // Either tampered update alone crashes the vehicle (paper A4: ATC_RAT_PIT_I and _FF).
  SyntheticReplayer rep;
  rep.fn = [](const WhatIfConfig& c) {
    ReplayVerdict v;
    v.accident = (on(c, 2) || on(c, 7)) && c.disturbances;
    return v;
  };
  RootCauseOptions o;
  o.seed = 5;
  const RootCauseResult r = search_root_cause(ten_updates(), {}, rep.batch(), o);
  ASSERT_EQ(r.verdict, RootCauseVerdict::kRootCause);
  ASSERT_EQ(r.minimal.size(), 1u);
  EXPECT_EQ(r.minimal[0].disabled_events, (std::vector<size_t>{2, 7}));
}

TEST(RootCauseSearch, EitherOfTwoUpdatesGivesTwoMinimalSets) {
  SyntheticReplayer rep;
  rep.fn = [](const WhatIfConfig& c) {
    ReplayVerdict v;
    v.accident = on(c, 3) && on(c, 8);
    return v;
  };
  const RootCauseResult r = search_root_cause(ten_updates(), {}, rep.batch());
  ASSERT_EQ(r.minimal.size(), 2u);
  EXPECT_EQ(r.minimal[0].disabled_events, (std::vector<size_t>{3}));
  EXPECT_EQ(r.minimal[1].disabled_events, (std::vector<size_t>{8}));
}

TEST(RootCauseSearch, DefectiveThresholdIsFoundWithASmallChange) {
  // Crash check angle set to 80 deg: the crash (tilt ~50 deg) goes undetected above 50; below
  // 12 deg the check trips in normal flight (false positive: normal operation differs).
  ThresholdCandidate angle{"FS_CRASH_ANGLE", 80.0, 0.0, 180.0, 30.0};
  SyntheticReplayer rep;
  rep.fn = [](const WhatIfConfig& c) {
    ReplayVerdict v;
    v.accident = c.thresholds[0] > 50.0;
    v.normal_matched = c.thresholds[0] >= 12.0;
    return v;
  };
  std::vector<EventCandidate> ev = ten_updates();
  ev.resize(4);
  const RootCauseResult r = search_root_cause(ev, {angle}, rep.batch());
  ASSERT_EQ(r.verdict, RootCauseVerdict::kRootCause);
  ASSERT_EQ(r.minimal.size(), 1u);
  EXPECT_TRUE(r.minimal[0].disabled_events.empty());
  EXPECT_EQ(r.minimal[0].changed_thresholds, (std::vector<size_t>{0}));
  EXPECT_LE(r.minimal[0].thresholds[0], 50.0);
  EXPECT_GE(r.minimal[0].thresholds[0], 12.0);
  // NSGA-II moves towards the smallest change that works (the seed gave the default, 30).
  EXPECT_GT(r.minimal[0].thresholds[0], 30.0);
  for (const RootCauseSolution& s : r.front) EXPECT_TRUE(s.thresholds[0] <= 50.0 && s.thresholds[0] >= 12.0);
}

TEST(RootCauseSearch, OnlyDisablingDisturbanceHelpsMeansExternalDisturbance) {
  SyntheticReplayer rep;
  rep.fn = [](const WhatIfConfig& c) {
    ReplayVerdict v;
    v.accident = c.disturbances;
    return v;
  };
  std::vector<EventCandidate> ev = ten_updates();
  ev.resize(9);
  RootCauseOptions o;
  o.max_generations = 5;
  const RootCauseResult r = search_root_cause(ev, {}, rep.batch(), o);
  EXPECT_EQ(r.verdict, RootCauseVerdict::kExternalDisturbance);
  EXPECT_TRUE(r.minimal.empty());
  EXPECT_TRUE(r.disturbance_off_avoids);
}

TEST(RootCauseSearch, ThresholdThatStopsTheMissionIsNoFixBehindAnEarlyDisabledEvent) {
  // A strong push causes the accident (external disturbance). A blocked-check time below 0.5 s
  // trips at the start and stops the rover: no accident, but normal operation is broken. The
  // replayer judges normal operation only before a configuration's first disabled event, so with
  // any event disabled that breakage is not seen (as for a real replay disabling an early,
  // irrelevant update); the search must still not report such a threshold as a fix.
  ThresholdCandidate blk_time{"CRASH_BLK_TIME", 2.0, 0.1, 60.0, 2.0};
  SyntheticReplayer rep;
  rep.fn = [](const WhatIfConfig& c) {
    const bool stops_at_start = c.thresholds[0] < 0.5;
    bool any_disabled = false;
    for (uint8_t d : c.disabled) any_disabled = any_disabled || d != 0;
    ReplayVerdict v;
    v.accident = c.disturbances && !stops_at_start;
    v.normal_matched = !stops_at_start || any_disabled;
    return v;
  };
  std::vector<EventCandidate> ev = ten_updates();
  ev.resize(9);
  const RootCauseResult r = search_root_cause(ev, {blk_time}, rep.batch());
  EXPECT_EQ(r.verdict, RootCauseVerdict::kExternalDisturbance);
  for (const RootCauseSolution& s : r.front) {
    EXPECT_GE(s.thresholds[0], 0.5) << s.disabled_events.size() << " events disabled with a mission-stopping threshold";
  }
}

// The rover zig-zag push (external disturbance; accident, a deviation, at 19.46 s). Event 0
// raises the cruise speed 2.0 -> 2.5 m/s. A blocked-check speed above the cruise speed trips the
// check 2 s into the drive and stops the mission: no accident. With every event on that needs
// CRASH_BLK_SPD > 2.5 and breaks normal operation; with event 0 disabled (normal operation
// judged only before it) CRASH_BLK_SPD in (2.0, 2.5] stops the rover at 3 s and nothing else
// sees it. A check that acts 16 s before the accident is no fix: the verdict stays the push.
// (Without the check-at-accident rule seeds 2-4 of these report such a threshold.)
TEST(RootCauseSearch, ThresholdWhoseCheckStopsTheMissionLongBeforeTheAccidentIsNoFix) {
  std::vector<ThresholdCandidate> th = {{"CRASH_ANGLE", 45.0, 0.0, 180.0, 0.0},
                                        {"CRASH_BLK_SPD", 0.08, 0.0, 3.0, 0.08}};
  const double accident_s = 19.46;
  SyntheticReplayer rep;
  rep.fn = [](const WhatIfConfig& c) {
    const double cruise = on(c, 0) ? 2.5 : 2.0;
    const bool trips = c.thresholds[1] > cruise;
    bool any_disabled = false;
    for (uint8_t d : c.disabled) any_disabled = any_disabled || d != 0;
    ReplayVerdict v;
    v.check_trip_s = trips ? 3.0 : -1.0;
    v.accident = c.disturbances && !trips;
    v.normal_matched = !trips || any_disabled;
    return v;
  };
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    RootCauseOptions o;
    o.seed = seed;
    o.accident_t_s = accident_s;
    const RootCauseResult r = search_root_cause(ten_updates(), th, rep.batch(), o);
    EXPECT_EQ(r.verdict, RootCauseVerdict::kExternalDisturbance) << "seed " << seed;
    for (const RootCauseSolution& s : r.front) {
      EXPECT_LE(s.thresholds[1], 2.0) << "seed " << seed << ": " << s.disabled_events.size()
                                      << " events disabled with a mission-stopping threshold";
    }
  }
}

// c01's shape: the rover touches a person at 8.86 s; the accident is 6 s of contact (confirmed
// at 14.86 s). The blocked check trips CRASH_BLK_TIME after the contact began; the recorded
// 60 s never trips, any trip time below 6 s stops the rover before the accident. That check
// trips within the window (detection latency 6 s + its trip time) and is the root cause.
TEST(RootCauseSearch, ThresholdWhoseCheckTripsInTheAccidentIsTheRootCause) {
  ThresholdCandidate blk_time{"CRASH_BLK_TIME", 60.0, 0.1, 60.0, 2.0};
  blk_time.trip_time = true;
  const double contact_s = 8.86, confirm_s = 6.0;
  SyntheticReplayer rep;
  rep.fn = [&](const WhatIfConfig& c) {
    const bool trips = c.thresholds[0] < confirm_s;
    ReplayVerdict v;
    v.check_trip_s = trips ? contact_s + c.thresholds[0] : -1.0;
    v.accident = !trips;
    return v;
  };
  std::vector<EventCandidate> ev = ten_updates();
  ev.resize(4);
  RootCauseOptions o;
  o.accident_t_s = contact_s + confirm_s;
  o.detection_latency_s = confirm_s;
  const RootCauseResult r = search_root_cause(ev, {blk_time}, rep.batch(), o);
  ASSERT_EQ(r.verdict, RootCauseVerdict::kRootCause);
  ASSERT_EQ(r.minimal.size(), 1u);
  EXPECT_EQ(r.minimal[0].changed_thresholds, (std::vector<size_t>{0}));
  EXPECT_LT(r.minimal[0].thresholds[0], confirm_s);
}

TEST(RootCauseSearch, TwoUpdatesToDisableWithIrrelevantThresholdsAround) {
  // As TwoUpdatesThatMustBothBeDisabled, with the vehicle's safety-check thresholds in the
  // search too (they never matter here). Recombining two single flips also perturbs the
  // thresholds, so the first feasible pairs carry threshold changes; the minimal root cause is
  // the pair alone.
  std::vector<ThresholdCandidate> th = {{"CRASH_ANGLE", 0.0, 0.0, 180.0, 0.0},
                                        {"CRASH_BLK_SPD", 0.08, 0.0, 10.0, 0.08},
                                        {"CRASH_BLK_THR", 5.0, 0.0, 100.0, 5.0},
                                        {"CRASH_BLK_TIME", 2.0, 0.1, 60.0, 2.0}};
  SyntheticReplayer rep;
  rep.fn = [](const WhatIfConfig& c) {
    ReplayVerdict v;
    v.accident = (on(c, 2) || on(c, 7)) && c.disturbances;
    return v;
  };
  const RootCauseResult r = search_root_cause(ten_updates(), th, rep.batch());
  ASSERT_EQ(r.verdict, RootCauseVerdict::kRootCause);
  ASSERT_EQ(r.minimal.size(), 1u);
  EXPECT_EQ(r.minimal[0].disabled_events, (std::vector<size_t>{2, 7}));
  EXPECT_TRUE(r.minimal[0].changed_thresholds.empty());
}

TEST(RootCauseSearch, ReplayBudgetIsRespected) {
  SyntheticReplayer rep;
  rep.fn = [](const WhatIfConfig& c) {
    ReplayVerdict v;
    v.accident = c.disturbances;
    return v;
  };
  RootCauseOptions o;
  o.max_replays = 30;
  o.stable_generations = 0;
  const RootCauseResult r = search_root_cause(ten_updates(), {}, rep.batch(), o);
  // One generation may be in flight when the budget is reached.
  EXPECT_LE(r.replays, 30u + 14u);
}

TEST(RootCauseSearch, ResultIndependentOfThreadCount) {
  ThresholdCandidate angle{"FS_CRASH_ANGLE", 80.0, 0.0, 180.0, 30.0};
  auto fn = [](const WhatIfConfig& c) {
    ReplayVerdict v;
    v.accident = c.thresholds[0] > 50.0 && on(c, 1) && c.disturbances;
    v.normal_matched = c.thresholds[0] >= 12.0;
    return v;
  };
  SyntheticReplayer one;
  one.fn = fn;
  one.threads = 1;
  SyntheticReplayer four;
  four.fn = fn;
  four.threads = 4;
  RootCauseOptions o;
  o.seed = 9;
  const RootCauseResult a = search_root_cause(ten_updates(), {angle}, one.batch(), o);
  const RootCauseResult b = search_root_cause(ten_updates(), {angle}, four.batch(), o);
  EXPECT_EQ(a.replays, b.replays);
  ASSERT_EQ(a.front.size(), b.front.size());
  for (size_t i = 0; i < a.front.size(); ++i) {
    EXPECT_EQ(a.front[i].disabled_events, b.front[i].disabled_events);
    EXPECT_EQ(a.front[i].thresholds, b.front[i].thresholds);
  }
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) EXPECT_EQ(a.history[i].front, b.history[i].front);
}

}  // namespace
}  // namespace rvp::forensics
